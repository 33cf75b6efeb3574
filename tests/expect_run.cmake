# Runs a program and checks its exit status and output (CTest's PASS_REGULAR_EXPRESSION alone
# would ignore the status): cmake -DSTATUS=N -DREGEX=R "-DCOMMAND=prog|arg|..." -P expect_run.cmake
# Fails on another status, on output not matching REGEX, and on any validation-layer message.
string(REPLACE "|" ";" COMMAND "${COMMAND}")
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
message("${all}")
if(NOT "${status}" STREQUAL "${STATUS}")
  message(FATAL_ERROR "exit status ${status}, expected ${STATUS}")
endif()
if(DEFINED REGEX AND NOT all MATCHES "${REGEX}")
  message(FATAL_ERROR "the output does not match: ${REGEX}")
endif()
if(all MATCHES "validation (error|warning):|VUID-|SYNC-HAZARD")
  message(FATAL_ERROR "the validation layer reported problems")
endif()
