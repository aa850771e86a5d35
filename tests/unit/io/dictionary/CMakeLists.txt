mlpgr_test(dictionaryTests
  SOURCES DictionaryParserTest.cpp DictionaryCorpusTest.cpp DictReaderTest.cpp KeySchemaTest.cpp
  DEPENDS mlpgr::dictionary
  LABEL unit)
