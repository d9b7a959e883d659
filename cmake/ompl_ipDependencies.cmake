# Finds what ompl_ip builds on, all from Debian bookworm packages, and says which package is missing.
# Used by the build and, installed next to ompl_ipConfig.cmake, by projects that find_package(ompl_ip).

macro(ompl_ip_missing what package)
    message(FATAL_ERROR "ompl_ip needs ${what}, which was not found. On Debian bookworm: apt-get install ${package}")
endmacro()

find_package(ompl QUIET CONFIG)
if(NOT ompl_FOUND AND NOT OMPL_FOUND)
    ompl_ip_missing("OMPL 1.5 (omplConfig.cmake)" "libompl-dev")
endif()
if(OMPL_VERSION VERSION_LESS 1.5)
    message(FATAL_ERROR "ompl_ip needs OMPL >= 1.5, found ${OMPL_VERSION}")
endif()
# OMPL 1.5.2 exports variables only; wrap them in a target.
if(NOT TARGET ompl_ip::ompl)
    add_library(ompl_ip::ompl INTERFACE IMPORTED)
    set_target_properties(ompl_ip::ompl PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
        INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()

find_package(Eigen3 3.3 QUIET CONFIG)
if(NOT Eigen3_FOUND)
    ompl_ip_missing("Eigen 3" "libeigen3-dev")
endif()

find_package(Boost 1.74 QUIET COMPONENTS program_options)
if(NOT Boost_FOUND)
    ompl_ip_missing("Boost >= 1.74 with program_options" "libboost-dev libboost-program-options-dev")
endif()

find_package(fcl 0.7 QUIET CONFIG)
if(NOT fcl_FOUND)
    ompl_ip_missing("FCL 0.7 (fcl-config.cmake)" "libfcl-dev")
endif()

find_package(PkgConfig QUIET)
if(NOT PKG_CONFIG_FOUND)
    ompl_ip_missing("pkg-config (to find Ipopt)" "pkg-config")
endif()
pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
if(NOT IPOPT_FOUND)
    ompl_ip_missing("Ipopt (pkg-config module ipopt)" "coinor-libipopt-dev")
endif()

find_package(assimp 5 QUIET CONFIG)
if(NOT assimp_FOUND)
    ompl_ip_missing("assimp 5 (assimpConfig.cmake)" "libassimp-dev")
endif()
