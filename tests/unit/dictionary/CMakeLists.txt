sph_add_gtest(dictionaryUnitTests
  SOURCES dictionaryTestSupport.cpp dictionaryParseTest.cpp dictionaryExpansionTest.cpp
          dictionaryLookupTest.cpp dictionarySyntaxErrorTest.cpp dictionaryEditTest.cpp
          dictionaryTextEditTest.cpp
  LIBS sphDictionary
  LABELS unit)

sph_add_gtest(sphDictionaryAppTests
  SOURCES dictionaryTestSupport.cpp sphDictionaryAppTest.cpp
  LIBS sphDictionary
  LABELS unit)
target_compile_definitions(sphDictionaryAppTests PRIVATE
  SPH_DICTIONARY_EXE="$<TARGET_FILE:sphDictionaryApp>")
add_dependencies(sphDictionaryAppTests sphDictionaryApp)
