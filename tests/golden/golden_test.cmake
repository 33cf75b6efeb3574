# One golden-image test: render with versor-view, compare with versor-diff.
# Inputs: VIEW, DIFF, NAME, GOLDEN_DIR, OUTPUT_DIR, VIEW_ARGS (a ;-list).
# On failure the actual image and a difference image stay in OUTPUT_DIR; after looking at them,
# tools/accept-goldens.sh copies the actual images over the goldens.
set(actual ${OUTPUT_DIR}/${NAME}.actual.png)
set(diff ${OUTPUT_DIR}/${NAME}.diff.png)
set(golden ${GOLDEN_DIR}/${NAME}.png)
file(MAKE_DIRECTORY ${OUTPUT_DIR})
file(REMOVE ${actual} ${diff})

execute_process(COMMAND ${VIEW} --headless --validation --out ${actual} ${VIEW_ARGS}
                RESULT_VARIABLE view_result OUTPUT_VARIABLE view_output ERROR_VARIABLE view_error)
message("${view_output}${view_error}")
if(NOT view_result EQUAL 0)
  message(FATAL_ERROR "versor-view failed (exit ${view_result}) for golden ${NAME}")
endif()
if(NOT EXISTS ${golden})
  message(FATAL_ERROR "no golden image ${golden}.\nLook at ${actual}; if it is right, run "
                      "tools/accept-goldens.sh and describe it in tests/golden/README.md.")
endif()
execute_process(COMMAND ${DIFF} ${golden} ${actual} --diff ${diff}
                RESULT_VARIABLE diff_result OUTPUT_VARIABLE diff_output ERROR_VARIABLE diff_error)
message("${diff_output}${diff_error}")
if(NOT diff_result EQUAL 0)
  message(FATAL_ERROR "golden ${NAME} does not match.\n  expected: ${golden}\n  actual:   ${actual}\n"
                      "  diff:     ${diff}\nIf the new image is right (look at it), run tools/accept-goldens.sh.")
endif()
file(REMOVE ${actual} ${diff})
