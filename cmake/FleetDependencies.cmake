# Finds every system dependency; a missing one stops configure with the Debian
# package that provides it (tools/fleet setup installs them all).
find_package(PkgConfig)
if(NOT PKG_CONFIG_FOUND)
  message(FATAL_ERROR "pkg-config not found: install the Debian package 'pkg-config'")
endif()

# fleet_require_pkg(<prefix> <pkg-config name> <debian package>)
macro(fleet_require_pkg prefix module debian)
  pkg_check_modules(${prefix} IMPORTED_TARGET ${module})
  if(NOT ${prefix}_FOUND)
    message(FATAL_ERROR "${module} not found: install the Debian package '${debian}' "
                        "(or run tools/fleet setup)")
  endif()
endmacro()

fleet_require_pkg(ODE ode libode-dev)
fleet_require_pkg(LCM lcm "liblcm-dev libglib2.0-dev")
fleet_require_pkg(EIGEN eigen3 libeigen3-dev)
fleet_require_pkg(YAMLCPP yaml-cpp libyaml-cpp-dev)
fleet_require_pkg(OSMESA osmesa libosmesa6-dev)
fleet_require_pkg(GLU glu libglu1-mesa-dev)

find_program(LCM_GEN lcm-gen)
if(NOT LCM_GEN)
  message(FATAL_ERROR "lcm-gen not found: install the Debian package 'liblcm-bin'")
endif()

find_package(nlohmann_json 3 QUIET)
if(NOT nlohmann_json_FOUND)
  message(FATAL_ERROR "nlohmann_json not found: install the Debian package 'nlohmann-json3-dev'")
endif()

find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
  message(FATAL_ERROR "CLI11 not found: install the Debian package 'libcli11-dev'")
endif()

find_package(OpenSSL QUIET COMPONENTS Crypto)
if(NOT OpenSSL_FOUND)
  message(FATAL_ERROR "OpenSSL not found: install the Debian package 'libssl-dev'")
endif()

find_package(Threads REQUIRED)

find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "GoogleTest not found: install the Debian packages 'libgtest-dev' and 'libgmock-dev'")
endif()
