# The fuzz corpus (issue 17): generate_corpus.py writes about a hundred
# nasty surfaces and grids into the build tree (the named cases of the issue,
# random index corruption, coordinate noise, truncated and bit-flipped files
# of every format); run_corpus.py runs odtmesh on each with a time limit and
# asserts a clean error or a valid mesh, never a signal, a hang or an
# invalid mesh with exit status 0. A hang is 240 CPU seconds of a case (120 s
# of both cores), so a busy machine does not turn slow cases into hangs.
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(odt_fuzz_corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus")

add_test(NAME fuzz.generate
  COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/generate_corpus.py
          --data ${PROJECT_SOURCE_DIR}/Data --out ${odt_fuzz_corpus})
set_tests_properties(fuzz.generate PROPERTIES FIXTURES_SETUP odt_fuzz_corpus TIMEOUT 120)

add_test(NAME fuzz.odtmesh
  COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.py
          --odtmesh $<TARGET_FILE:odtmesh> --corpus ${odt_fuzz_corpus} --timeout 240 --jobs 2)
set_tests_properties(fuzz.odtmesh PROPERTIES FIXTURES_REQUIRED odt_fuzz_corpus TIMEOUT 1800 PROCESSORS 2)

odt_default_test_timeouts()
