# docs/case-file.md is the output of `pipeline schema`, byte for byte: the case-file
# reference is generated from the parameter declarations, and this check fails when the
# committed copy no longer matches them.
#   cmake -DEXE=<pipeline> -DDOC=<docs/case-file.md> -P CheckCaseFileDoc.cmake
if(NOT EXE OR NOT DOC)
  message(FATAL_ERROR "CheckCaseFileDoc.cmake needs -DEXE=<pipeline executable> -DDOC=<docs/case-file.md>")
endif()
execute_process(COMMAND "${EXE}" schema
  OUTPUT_VARIABLE generated
  ERROR_VARIABLE errors
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "`${EXE} schema` failed (exit ${status}): ${errors}")
endif()
if(NOT EXISTS "${DOC}")
  message(FATAL_ERROR "${DOC} is missing. Regenerate it: build/pipeline/pipeline schema > docs/case-file.md")
endif()
file(READ "${DOC}" committed)
if(NOT committed STREQUAL generated)
  message(FATAL_ERROR "${DOC} is not what `pipeline schema` prints now (it is generated from the "
                      "parameter declarations; do not edit it by hand). Regenerate it: build/pipeline/pipeline schema > docs/case-file.md")
endif()
