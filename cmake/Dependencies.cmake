# Dependency lookup. Everything comes from Debian packages (scripts/setup.sh); nothing downloads.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO IMPORTED_TARGET cairo)
# Line editing for meo chat on a terminal (optional: plain line reading without it).
pkg_check_modules(LIBEDIT IMPORTED_TARGET libedit)

if(MEO_WITH_CURL)
  find_package(CURL)
  if(NOT CURL_FOUND)
    message(WARNING "MEO_WITH_CURL is ON but libcurl was not found; the LLM layer is disabled")
    set(MEO_WITH_CURL OFF)
  endif()
endif()
if(MEO_WITH_TORCH)
  find_package(Torch QUIET)
  if(NOT Torch_FOUND)
    message(WARNING "MEO_WITH_TORCH is ON but libtorch was not found; the diffusion layer is disabled")
    set(MEO_WITH_TORCH OFF)
  endif()
endif()
message(STATUS "meo: torch=${MEO_WITH_TORCH} curl=${MEO_WITH_CURL} cairo=${CAIRO_FOUND}")

# Warnings for our own targets.
function(meo_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()
