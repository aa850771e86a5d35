mlpgr_library(dictionary
  SOURCES Dictionary.cpp DictionaryParser.cpp DictReader.cpp EditDistance.cpp KeySchema.cpp
  DEPENDS mlpgr::core)
if(MLPGR_FUZZ)
  # Coverage instrumentation for libFuzzer plus sanitizers (the fuzz target links the runtimes).
  target_compile_options(mlpgr_dictionary PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
endif()
