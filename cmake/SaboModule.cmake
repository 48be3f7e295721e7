# sabo_module(NAME <name> DEPS <targets...>): a static library built from every .cpp
# below the module's folder (an INTERFACE library when there is none), exported as
# sabo::<name>, linking DEPS publicly.
#
# Headers are included by their path from the repository root ("terrain/Heightfield.hpp",
# "pipeline/case/CaseFile.hpp"), yet the repository root is on no include path, so that
# a module reaches only the headers of what it declares. Each module has its own include
# root in the build tree, include-roots/<name>/, holding one symlink at the module's path
# (include-roots/case/pipeline/case -> <source>/pipeline/case). That root is the
# module's PUBLIC include directory: a target sees its own root and, through
# target_link_libraries, the roots of the modules it links (and of their public
# dependencies). A header of any other module is not found: a wrong-way include fails at
# compile time. Checked by adding #include "pipeline/analyse/Analyse.hpp" to
# pipeline/simulate/Simulate.cpp, which then fails with
#   fatal error: pipeline/analyse/Analyse.hpp: No such file or directory
# The CTest tests "layout: ..." (tests/CMakeLists.txt) repeat that check for a few
# forbidden arrows, and fail when such an include would compile.
#
# Modules do not nest (a module's folder holds no other module): the inner one's sources
# would be built twice and its headers reachable through the outer root.
function(sabo_module)
  cmake_parse_arguments(M "" "NAME" "DEPS" ${ARGN})
  file(GLOB_RECURSE nested RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
  if(nested)
    message(FATAL_ERROR "sabo_module(${M_NAME}): ${CMAKE_CURRENT_SOURCE_DIR} holds other modules (${nested})")
  endif()

  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  set(root ${PROJECT_BINARY_DIR}/include-roots/${M_NAME})
  get_filename_component(parent ${root}/${rel} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${rel} SYMBOLIC)

  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX ".*/main\\.cpp$")
  if(srcs)
    add_library(sabo_${M_NAME} STATIC ${srcs})
    target_include_directories(sabo_${M_NAME} PUBLIC ${root})
    target_link_libraries(sabo_${M_NAME} PUBLIC ${M_DEPS} PRIVATE sabo_warnings)
    target_compile_features(sabo_${M_NAME} PUBLIC cxx_std_20)
  else()  # a module with headers only (so far)
    add_library(sabo_${M_NAME} INTERFACE)
    target_include_directories(sabo_${M_NAME} INTERFACE ${root})
    target_link_libraries(sabo_${M_NAME} INTERFACE ${M_DEPS})
  endif()
  add_library(sabo::${M_NAME} ALIAS sabo_${M_NAME})
endfunction()
