# The readers' fuzz entries, shared by the libFuzzer targets and the replay test (tests/test_fuzz_replay.cpp).
add_library(ompl_ip_fuzz_entries STATIC FuzzEntries.cpp)
target_include_directories(ompl_ip_fuzz_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_ip_fuzz_entries PUBLIC ompl_ip)
target_compile_options(ompl_ip_fuzz_entries PRIVATE ${OMPL_IP_WARNING_FLAGS})

# The libFuzzer targets (clang only): fuzz/run_fuzzers.sh builds and runs them.
if(OMPL_IP_FUZZ)
    foreach(reader problem path mesh mesh_file_in_process)
        set(target fuzz_${reader}_file)
        if(reader STREQUAL "mesh_file_in_process")
            set(target fuzz_mesh_file_in_process)
        endif()
        add_executable(${target} ${target}.cpp)
        target_link_libraries(${target} PRIVATE ompl_ip_fuzz_entries)
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
        set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
    endforeach()
endif()
