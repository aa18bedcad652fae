# OpenFOAM-syntax dictionaries: tokenizer, parser with #include/$var/#eval,
# typed look-up with file:line errors, editing and writing.
add_library(sphDictionary STATIC
  dictionary.cpp
  dictionaryLexer.cpp
  dictionaryParser.cpp
  dictionaryEval.cpp
  dictionaryValue.cpp
  dictionaryLookup.cpp
  dictionaryEdit.cpp
  dictionaryWrite.cpp
  dictionaryTextEdit.cpp
  dictionaryEditCheck.cpp
  nearestWord.cpp)
target_link_libraries(sphDictionary PUBLIC sphCore)
