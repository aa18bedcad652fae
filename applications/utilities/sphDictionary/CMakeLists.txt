# sphDictionary: query and edit dictionaries from the shell (like foamDictionary).
# The target is sphDictionaryApp because the library is called sphDictionary.
add_executable(sphDictionaryApp sphDictionary.cpp)
set_target_properties(sphDictionaryApp PROPERTIES OUTPUT_NAME sphDictionary)
target_link_libraries(sphDictionaryApp PRIVATE sphDictionary sphAppCommon)
