# tests/fuzz: libFuzzer targets for every parser of outside input, built by clang with ASan and
# UBSan in a tree of their own (configure with -DAUTOROT_FUZZ=ON and CC=clang-14; scripts/test
# and scripts/fuzz do). Only the parsers' sources are compiled here, not the libraries around
# them, so the model's GCC-only flags (-fcx-limited-range in sim/model) never reach clang.
# Each target is a ctest test that fuzzes for AUTOROT_FUZZ_SECONDS from its committed seed
# corpus (corpus/NAME) and fails on any finding; README.md says how to add one.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AUTOROT_FUZZ needs clang with libFuzzer (Debian: clang-14, "
                      "libclang-rt-14-dev): configure with CC=clang-14")
endif()

set(AUTOROT_FUZZ_SECONDS 8 CACHE STRING "Seconds each fuzz target runs as a ctest test")

set(fuzz_compile -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1)
set(fuzz_link -fsanitize=fuzzer,address,undefined)

# The parsers and what they call, by source file (add a parser's files here).
set(src ${PROJECT_SOURCE_DIR})
set(AUTOROT_FUZZ_PARSER_SOURCES
  ${src}/sim/base/version.c
  ${src}/sim/files/file_error.c
  ${src}/sim/files/hash.c
  ${src}/sim/files/json_where.c
  ${src}/sim/files/json_doc.c
  ${src}/sim/files/heli_file.c
  ${src}/sim/files/scenario.c
  ${src}/sim/files/atomic_file.c
  ${src}/sim/model/heli.c
  ${src}/sim/model/atmos.c
  ${src}/sim/model/model.c
  ${src}/input/recording.c
  ${src}/input/mapping.c
  ${src}/input/mapping_file.c
  ${src}/input/script.c
  ${src}/app/view/hv_inset.c
  ${src}/app/debrief/measure_info.c
  ${src}/app/lesson/lesson_file.c
  ${src}/app/sweep/sweep_plan.c
)
add_library(autorot_fuzz_parsers STATIC ${AUTOROT_FUZZ_PARSER_SOURCES})
target_include_directories(autorot_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(autorot_fuzz_parsers PRIVATE ${AUTOROT_GENERATED_DIR})
add_dependencies(autorot_fuzz_parsers autorot_version_header)
target_compile_options(autorot_fuzz_parsers PRIVATE ${fuzz_compile})
target_link_libraries(autorot_fuzz_parsers PUBLIC PkgConfig::JANSSON PkgConfig::SDL2 ${MATH_LIB})
autorot_warnings(autorot_fuzz_parsers)

# autorot_fuzz(NAME): tests/fuzz/NAME.c against the parsers, seeded from corpus/NAME.
function(autorot_fuzz name)
  add_executable(${name} ${name}.c)
  target_compile_options(${name} PRIVATE ${fuzz_compile})
  target_compile_definitions(${name} PRIVATE AUTOROT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE ${fuzz_link})
  target_link_libraries(${name} PRIVATE autorot_fuzz_parsers)
  autorot_warnings(${name})
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzz $<TARGET_FILE:${name}>
                   ${AUTOROT_FUZZ_SECONDS} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction()

autorot_fuzz(fuzz_heli_file)
autorot_fuzz(fuzz_scenario_file)
autorot_fuzz(fuzz_recording)
autorot_fuzz(fuzz_hv_inset)
autorot_fuzz(fuzz_json_where)
autorot_fuzz(fuzz_input_mapping)
autorot_fuzz(fuzz_input_script)
autorot_fuzz(fuzz_lesson_file)
autorot_fuzz(fuzz_sweep_plan)
# A new parser of outside input: README.md, "Adding a target".
