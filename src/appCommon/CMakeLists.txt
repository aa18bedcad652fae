# Command line, banner, ExecutionTime/End and error exit shared by every application.
add_library(sphAppCommon STATIC application.cpp)
target_link_libraries(sphAppCommon PUBLIC sphCore)
