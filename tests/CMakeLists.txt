find_package(GTest REQUIRED)
include(GoogleTest)

add_library(ompl_ip_test_common STATIC common/FiniteDifference.cpp common/CliRunner.cpp common/TestMain.cpp)
target_compile_definitions(ompl_ip_test_common PRIVATE OMPL_IP_CLI="$<TARGET_FILE:ompl_ip_cli>")
target_include_directories(ompl_ip_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(ompl_ip_test_common PUBLIC ompl_ip ompl_ip_viz ompl_ip_tools GTest::gtest)
target_compile_options(ompl_ip_test_common PRIVATE ${OMPL_IP_WARNING_FLAGS})

# OMPL.app's own problems are read from a folder of the user's (their licence forbids redistribution): the tests
# that run them skip, and say so, when neither this variable nor the environment variable of the same name is set.
set(OMPLAPP_RESOURCES "$ENV{OMPLAPP_RESOURCES}" CACHE PATH
    "OMPL.app's resources folder (holding 2D/ and 3D/) for the tests that run its problems; empty: skipped")

# One executable per test file; each of its tests shows up in ctest.
file(GLOB OMPL_IP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${OMPL_IP_TEST_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ompl_ip_test_common fcl assimp::assimp Boost::program_options)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
    target_compile_options(${name} PRIVATE ${OMPL_IP_WARNING_FLAGS})
    target_compile_definitions(${name} PRIVATE
        OMPL_IP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        OMPL_IP_CLI="$<TARGET_FILE:ompl_ip_cli>"
        OMPLAPP_RESOURCES_DIR="${OMPLAPP_RESOURCES}")
    if(name STREQUAL "test_fuzz_replay")
        target_link_libraries(${name} PRIVATE ompl_ip_fuzz_entries)
    endif()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 120)
endforeach()

# find_package(ompl_ip) from a consumer project against the installed tree, and the installed programs run from
# the prefix without LD_LIBRARY_PATH. The consumer searches the build's CMAKE_PREFIX_PATH too and is given its
# ompl_DIR, so that it finds the OMPL the build found (one built into its own prefix, say) and not another.
add_test(NAME InstalledPackage.ConsumerProjectBuildsAndRuns
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer "-DCONSUMER_CXX_FLAGS=${OMPL_IP_SANITIZE_FLAGS}"
            "-DCONSUMER_PREFIX_PATH=${CMAKE_PREFIX_PATH}" "-DCONSUMER_OMPL_DIR=${ompl_DIR}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(InstalledPackage.ConsumerProjectBuildsAndRuns PROPERTIES TIMEOUT 600)

# The demo of a user's own program (their SE(3) space and FCL checker, RRTConnect refined by ompl_ip): it exits 0 only
# when every path it prints passes the user's own check and its picture is written.
add_test(NAME Demos.RefineUserPath
    COMMAND demo_RefineUserPath ${PROJECT_SOURCE_DIR}/benchmarks/problems/meshes/wall_hole_L_robot.dae
            ${PROJECT_SOURCE_DIR}/benchmarks/problems/meshes/wall_hole_L_env.dae
            ${CMAKE_CURRENT_BINARY_DIR}/refine_user_path.svg 30)
set_tests_properties(Demos.RefineUserPath PROPERTIES TIMEOUT 300)
