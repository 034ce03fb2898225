# MEO_PCH: precompiled headers for the core and the rule translator (the standard containers and Eigen, which
# nearly every source includes through meo/core/math/rotation.hpp). They cut the demo's compile by
# about a quarter of its CPU time (docs/BENCHMARKS.md, "The demo's own build"). Off by default: a
# precompiled header includes itself in every source, which would hide a missing #include.
option(MEO_PCH "Precompile the standard headers and Eigen for the core and the rule translator" OFF)
if(MEO_PCH)
  # Only the two large object libraries: a header costs about as much to precompile as a few sources.
  foreach(t meo_core_objects meo_llm_objects)
    if(TARGET ${t})
      target_precompile_headers(${t} PRIVATE <algorithm> <map> <memory> <optional> <string> <vector> <Eigen/Core>
                                <Eigen/Geometry>)
    endif()
  endforeach()
endif()
