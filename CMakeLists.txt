cmake_minimum_required(VERSION 3.22)
project(ompl_ip VERSION 0.3.0 DESCRIPTION "Interior-point trajectory optimization planners for OMPL" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build the ompl_ip library as a shared library" ON)
option(OMPL_IP_BUILD_TESTS "Build the tests" ON)
option(OMPL_IP_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(OMPL_IP_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(ompl_ipDependencies)   # finds OMPL, FCL, Eigen, Boost, Ipopt with clear messages
message(STATUS "ompl_ip: OMPL ${OMPL_VERSION} (${ompl_DIR})")

# Sanitizers for every target of the project (library, programs, tests, benchmarks): tools/run_sanitizers.sh
# builds the suite with address,undefined and with thread. Third-party libraries stay uninstrumented.
set(OMPL_IP_SANITIZE "" CACHE STRING "Sanitizers: a comma-separated list of address, undefined, leak, thread (empty: none)")
if(OMPL_IP_SANITIZE)
    string(REPLACE "," ";" OMPL_IP_SANITIZERS "${OMPL_IP_SANITIZE}")
    foreach(sanitizer ${OMPL_IP_SANITIZERS})
        if(NOT sanitizer MATCHES "^(address|undefined|leak|thread)$")
            message(FATAL_ERROR "OMPL_IP_SANITIZE=${OMPL_IP_SANITIZE}: unknown sanitizer '${sanitizer}' "
                                "(address, undefined, leak, thread)")
        endif()
    endforeach()
    if("thread" IN_LIST OMPL_IP_SANITIZERS AND ("address" IN_LIST OMPL_IP_SANITIZERS OR "leak" IN_LIST OMPL_IP_SANITIZERS))
        message(FATAL_ERROR "OMPL_IP_SANITIZE=${OMPL_IP_SANITIZE}: thread cannot be combined with address or leak")
    endif()
    set(OMPL_IP_SANITIZE_FLAGS -fsanitize=${OMPL_IP_SANITIZE} -fno-omit-frame-pointer -g)
    add_compile_options(${OMPL_IP_SANITIZE_FLAGS})
    add_link_options(-fsanitize=${OMPL_IP_SANITIZE})
    message(STATUS "ompl_ip: sanitizers ${OMPL_IP_SANITIZE}")
endif()

# libFuzzer targets for the readers (fuzz/): clang only; every target gets libFuzzer's coverage instrumentation.
option(OMPL_IP_FUZZ "Build the libFuzzer targets of the problem, path and mesh readers (clang)" OFF)
if(OMPL_IP_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "OMPL_IP_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(OMPL_IP_WARNING_FLAGS -Wall -Wextra)
if(OMPL_IP_WARNINGS_AS_ERRORS)
    list(APPEND OMPL_IP_WARNING_FLAGS -Werror)
endif()

# ---------------------------------------------------------------- the libraries
# ompl_ip: planners, optimization, geometry, geodesic, robot, io, util (the child process that holds assimp's
# import stays here). ompl_ip_viz: SVG pictures (src/viz). ompl_ip_tools: the isolated benchmark (src/tools). A
# host that only plans links ompl_ip alone.
file(GLOB_RECURSE OMPL_IP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(FILTER OMPL_IP_SOURCES EXCLUDE REGEX "/src/(viz|tools)/")
add_library(ompl_ip ${OMPL_IP_SOURCES})
add_library(ompl_ip::ompl_ip ALIAS ompl_ip)
target_include_directories(ompl_ip PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_ip
    PUBLIC ompl_ip::ompl Eigen3::Eigen Boost::boost
    PRIVATE fcl PkgConfig::IPOPT assimp::assimp Boost::program_options ${CMAKE_DL_LIBS})
target_compile_options(ompl_ip PRIVATE ${OMPL_IP_WARNING_FLAGS})
# Before 1.0 every minor version may break the API and the ABI (the package is SameMinorVersion compatible), so the SONAME carries it.
set(OMPL_IP_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set_target_properties(ompl_ip PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${OMPL_IP_SOVERSION}
    POSITION_INDEPENDENT_CODE ON)

foreach(part viz tools)
    file(GLOB OMPL_IP_${part}_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${part}/*.cpp")
    add_library(ompl_ip_${part} ${OMPL_IP_${part}_SOURCES})
    add_library(ompl_ip::ompl_ip_${part} ALIAS ompl_ip_${part})
    target_link_libraries(ompl_ip_${part} PUBLIC ompl_ip)
    target_compile_options(ompl_ip_${part} PRIVATE ${OMPL_IP_WARNING_FLAGS})
    set_target_properties(ompl_ip_${part} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${OMPL_IP_SOVERSION}
        POSITION_INDEPENDENT_CODE ON INSTALL_RPATH_USE_LINK_PATH ON)
endforeach()

# ---------------------------------------------------------------- the command-line program
file(GLOB OMPL_IP_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ompl_ip/*.cpp")
add_executable(ompl_ip_cli ${OMPL_IP_CLI_SOURCES})
set_target_properties(ompl_ip_cli PROPERTIES OUTPUT_NAME ompl_ip RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
target_link_libraries(ompl_ip_cli PRIVATE ompl_ip ompl_ip_viz ompl_ip_tools Boost::program_options)
target_compile_options(ompl_ip_cli PRIVATE ${OMPL_IP_WARNING_FLAGS})

# ---------------------------------------------------------------- demos
file(GLOB OMPL_IP_DEMOS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/demos/*.cpp")
foreach(demo ${OMPL_IP_DEMOS})
    get_filename_component(name ${demo} NAME_WE)
    add_executable(demo_${name} ${demo})
    set_target_properties(demo_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
    target_link_libraries(demo_${name} PRIVATE ompl_ip ompl_ip_viz fcl)  # RefineUserPath's own checker uses FCL
    target_compile_options(demo_${name} PRIVATE ${OMPL_IP_WARNING_FLAGS})
endforeach()

# ---------------------------------------------------------------- install and the exported package
include(CMakePackageConfigHelpers)
install(TARGETS ompl_ip ompl_ip_viz ompl_ip_tools EXPORT ompl_ipTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The installed programs find the installed library relative to themselves, in whatever prefix they are installed
# or moved to, with no LD_LIBRARY_PATH (the build tree keeps CMake's absolute build RPATH). The installed library and
# programs also find the libraries they link from outside the system's folders (an OMPL built into its own prefix)
# through their install RPATH: a dependency in the system's folders adds nothing to it.
set_target_properties(ompl_ip PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
file(RELATIVE_PATH OMPL_IP_BIN_TO_LIB "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set(OMPL_IP_PROGRAMS ompl_ip_cli)
foreach(demo ${OMPL_IP_DEMOS})
    get_filename_component(name ${demo} NAME_WE)
    list(APPEND OMPL_IP_PROGRAMS demo_${name})
endforeach()
set_target_properties(${OMPL_IP_PROGRAMS} PROPERTIES INSTALL_RPATH "$ORIGIN/${OMPL_IP_BIN_TO_LIB}"
    INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS ${OMPL_IP_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The project's problem files (box worlds and its own generated meshes), for the demo and the CLI.
install(DIRECTORY benchmarks/problems/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_ip/problems
    FILES_MATCHING PATTERN "*.cfg" PATTERN "*.dae" PATTERN "*.obj" PATTERN "*.stl" PATTERN "*.ply" PATTERN "*.off")
install(DIRECTORY include/ompl_ip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(OMPL_IP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_ip)
install(EXPORT ompl_ipTargets NAMESPACE ompl_ip:: DESTINATION ${OMPL_IP_CMAKE_DIR})
configure_package_config_file(cmake/ompl_ipConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/ompl_ipConfig.cmake"
    INSTALL_DESTINATION ${OMPL_IP_CMAKE_DIR})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/ompl_ipConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ompl_ipConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/ompl_ipConfigVersion.cmake"
    cmake/ompl_ipDependencies.cmake DESTINATION ${OMPL_IP_CMAKE_DIR})

# ---------------------------------------------------------------- tests, fuzzing and benchmarks
add_subdirectory(fuzz)
if(OMPL_IP_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(OMPL_IP_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
