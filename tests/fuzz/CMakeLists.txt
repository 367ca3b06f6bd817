# The libFuzzer target of the YAML loaders (tools/fuzz.sh). It links corridor_spec alone, so a fuzz
# build compiles the loaders, nav/ and sensors/, and none of Bullet, Embree or the simulation.
add_executable(yaml_loaders_fuzz yaml_loaders_fuzz.cpp)
target_link_libraries(yaml_loaders_fuzz PRIVATE corridor_spec corridor_warnings)
target_link_options(yaml_loaders_fuzz PRIVATE -fsanitize=fuzzer)
target_compile_definitions(yaml_loaders_fuzz PRIVATE CORRIDOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The libFuzzer target of the journal's failing writes (tools/fuzz.sh): sim/io's file calls alone.
add_executable(line_journal_fuzz line_journal_fuzz.cpp)
target_link_libraries(line_journal_fuzz PRIVATE corridor_file_io corridor_warnings)
target_link_options(line_journal_fuzz PRIVATE -fsanitize=fuzzer)
