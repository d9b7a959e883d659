# Installs the build tree into a fresh prefix, configures and builds tests/consumer against it with
# find_package(ompl_ip), and runs the result; then runs the installed `ompl_ip plan` and demo from the prefix with
# LD_LIBRARY_PATH unset (they must find the installed library through their relative RPATH) on the installed
# problem files. Arguments: -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DCONSUMER_CXX_FLAGS=...] (the
# sanitizer flags of a sanitized build, as a ;-list: the consumer is built with the same ones)
# [-DCONSUMER_PREFIX_PATH=...] (the build's CMAKE_PREFIX_PATH, a ;-list searched after the install prefix)
# [-DCONSUMER_OMPL_DIR=...] (the build's ompl_DIR: the consumer finds the same OMPL).
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/install")
string(REPLACE ";" " " consumerFlags "${CONSUMER_CXX_FLAGS}")
set(run "${CMAKE_COMMAND};-E;env;--unset=LD_LIBRARY_PATH")
set(problems "${prefix}/share/ompl_ip/problems")
# Each step below is a ;-list: the consumer's prefix path keeps its own ;s escaped.
set(consumerPrefixPath "${prefix}")
if(CONSUMER_PREFIX_PATH)
    string(REPLACE ";" "\\;" consumerPrefixPath "${prefix};${CONSUMER_PREFIX_PATH}")
endif()
set(consumerOmpl "")
if(CONSUMER_OMPL_DIR)
    set(consumerOmpl "-Dompl_DIR=${CONSUMER_OMPL_DIR};")
endif()
foreach(step
        "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${prefix}"
        "${CMAKE_COMMAND};-S;${SOURCE_DIR}/tests/consumer;-B;${WORK_DIR}/build;-DCMAKE_PREFIX_PATH=${consumerPrefixPath};${consumerOmpl}-DCMAKE_BUILD_TYPE=Release;-DCMAKE_CXX_FLAGS=${consumerFlags};-DCMAKE_EXE_LINKER_FLAGS=${consumerFlags}"
        "${CMAKE_COMMAND};--build;${WORK_DIR}/build"
        "${WORK_DIR}/build/consumer"
        "${run};${prefix}/bin/ompl_ip;plan;${problems}/planar_easy.cfg;--planner;RRTConnect;--time;5;--seed;1"
        "${run};${prefix}/bin/demo_PlanNarrowPassage;${problems}/planar_easy.cfg;${WORK_DIR}/demo.svg;5")
    execute_process(COMMAND ${step} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "consumer test: `${step}` failed (${result}):\n${out}\n${err}")
    endif()
    message(STATUS "consumer test: ${step}: ${out}")
endforeach()
# What the installed programs printed: the plan's outcome, and the demo's three planners and its picture.
execute_process(COMMAND ${run} ${prefix}/bin/ompl_ip plan ${problems}/planar_easy.cfg --planner RRTConnect --time 5
                        --seed 1 OUTPUT_VARIABLE planned RESULT_VARIABLE result)
if(NOT result EQUAL 0 OR NOT planned MATCHES "planar_easy: RRTConnect, exact, independently valid")
    message(FATAL_ERROR "consumer test: the installed ompl_ip plan printed:\n${planned}")
endif()
if(NOT EXISTS "${WORK_DIR}/demo.svg")
    message(FATAL_ERROR "consumer test: the installed demo wrote no picture")
endif()
