# sabo_module(NAME <name> DEPS <targets...>): a static library built from every
# .cpp below the module's folder, exported as sabo::<name>. Headers are included
# from the repository root ("terrain/Heightfield.hpp").
function(sabo_module)
  cmake_parse_arguments(M "" "NAME" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX ".*/main\\.cpp$")
  if(srcs)
    add_library(sabo_${M_NAME} STATIC ${srcs})
    target_include_directories(sabo_${M_NAME} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(sabo_${M_NAME} PUBLIC ${M_DEPS} PRIVATE sabo_warnings)
    target_compile_features(sabo_${M_NAME} PUBLIC cxx_std_20)
  else()  # a module with headers only (so far)
    add_library(sabo_${M_NAME} INTERFACE)
    target_include_directories(sabo_${M_NAME} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(sabo_${M_NAME} INTERFACE ${M_DEPS})
  endif()
  add_library(sabo::${M_NAME} ALIAS sabo_${M_NAME})
endfunction()
