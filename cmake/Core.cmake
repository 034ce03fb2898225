# The core: the objects of src/core, the rule translator (src/llm) and the infill choice
# (src/diffusion). libmeo.so holds them (capi/CMakeLists.txt) and exports their C++ symbols to meo's
# own modules and programs: libmeo_diffusion.so, libmeo_llm.so, libmeo_fbx.so, the CLI and its
# modules link libmeo.so, so one copy of the core runs in a process, with one set of limits, one log
# sink and one vocabulary (docs/ARCHITECTURE.md, "Modules"). `meo_core` names it for the targets of
# this build. A fuzzing build (MEO_CORE_SHARED off) links the same objects as a static archive
# instead: the sanitizers' runtimes are simpler to link into one program.
set(MEO_CORE_OBJECT_LIBRARIES meo_core_objects meo_llm_objects meo_infill_choice_objects)
set(MEO_CORE_OBJECTS)
foreach(objects ${MEO_CORE_OBJECT_LIBRARIES})
  list(APPEND MEO_CORE_OBJECTS $<TARGET_OBJECTS:${objects}>)
endforeach()
if(MEO_CORE_SHARED)
  add_library(meo_core INTERFACE)
  target_link_libraries(meo_core INTERFACE meo meo_core_headers)
else()
  add_library(meo_core STATIC ${MEO_CORE_OBJECTS})
  target_link_libraries(meo_core PUBLIC $<BUILD_INTERFACE:meo_core_headers> PRIVATE ${CMAKE_DL_LIBS}
                                                                                    nlohmann_json::nlohmann_json)
endif()
