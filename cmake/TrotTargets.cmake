# Shared helpers so each top-level folder declares its library in a few lines.

set(TROT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
                  -Wcast-align -Woverloaded-virtual)

function(trot_apply_warnings target)
  target_compile_options(${target} PRIVATE ${TROT_WARNINGS})
endfunction()

# The layers, lowest first (DESIGN.md): a library may link only libraries of lower layers, so
# the pipeline stages (vision, worldmodel, motion, behaviors) never see one another and nothing
# sees the composition root or the simulator. trot_check_layers() enforces it at configure time;
# tests/layering checks the #include lines of every folder the same way.
set(TROT_LAYERS platform framework stage root sim tools)

# trot_library(NAME <target> LAYER <layer> DIR <folder> [DEPS ...] [PRIVATE_DEPS ...] [EXCLUDE <regex>])
# Sources: every .cpp under <folder>/src; public headers: <folder>/include only.
function(trot_library)
  cmake_parse_arguments(ARG "" "NAME;LAYER;DIR;EXCLUDE" "DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT ARG_LAYER IN_LIST TROT_LAYERS)
    message(FATAL_ERROR "${ARG_NAME}: LAYER '${ARG_LAYER}' is not one of ${TROT_LAYERS}")
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${ARG_DIR}/src/*.cpp)
  if(ARG_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "${ARG_EXCLUDE}")
  endif()
  if(NOT sources)
    message(FATAL_ERROR "${ARG_NAME}: no sources under ${ARG_DIR}/src")
  endif()
  add_library(${ARG_NAME} STATIC ${sources})
  target_include_directories(${ARG_NAME} PUBLIC ${ARG_DIR}/include PRIVATE ${ARG_DIR}/src)
  target_link_libraries(${ARG_NAME} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${ARG_NAME} PROPERTIES TROT_LAYER ${ARG_LAYER})
  set_property(GLOBAL APPEND PROPERTY TROT_LIBRARIES ${ARG_NAME})
  trot_apply_warnings(${ARG_NAME})
endfunction()

# Fails configuration when a project library links one of its own layer or of a layer above it.
# Call once, after every folder has declared its libraries.
function(trot_check_layers)
  get_property(libraries GLOBAL PROPERTY TROT_LIBRARIES)
  foreach(library ${libraries})
    get_target_property(layer ${library} TROT_LAYER)
    list(FIND TROT_LAYERS ${layer} rank)
    get_target_property(links ${library} LINK_LIBRARIES)
    foreach(dep ${links})
      if(TARGET ${dep})
        get_target_property(dep_layer ${dep} TROT_LAYER)
        if(dep_layer)
          list(FIND TROT_LAYERS ${dep_layer} dep_rank)
          if(NOT dep_rank LESS rank)
            message(FATAL_ERROR "layering: ${library} (layer ${layer}) links ${dep} (layer ${dep_layer}); "
                                "a library may use only the layers below its own: ${TROT_LAYERS}")
          endif()
        endif()
      endif()
    endforeach()
  endforeach()
endfunction()

# trot_test_suite(<area> [DEPS ...]): tests/unit/<area>/*.cpp -> trot_tests_<area>, its tests
# labelled "unit" and <area> (ctest -L worldmodel)
function(trot_test_suite area)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(trot_suite_area ${area})
  set(trot_suite_sources ${sources})
  set(trot_suite_deps ${ARG_DEPS})
  set(trot_suite_tests_dir ${CMAKE_CURRENT_SOURCE_DIR})
  add_subdirectory(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/test_suite ${CMAKE_CURRENT_BINARY_DIR}/unit_${area})
endfunction()
