add_executable(sphFsiFoam sphFsiFoam.cpp)
target_link_libraries(sphFsiFoam PRIVATE sphSolver sphAppCommon)
