# Runs one camanim command and checks its exit code, stderr and stdout.
# -D PROGRAM=exe ARGS="arg|arg|..."  EXPECT_CODE=N  [STDERR_REGEX=re] [STDOUT_REGEX=re]
# [EXPECTED_STDOUT=file]  [WORKING_DIRECTORY=dir]
if(NOT DEFINED WORKING_DIRECTORY)
  set(WORKING_DIRECTORY ".")
endif()
string(REPLACE "|" ";" arguments "${ARGS}")
execute_process(COMMAND "${PROGRAM}" ${arguments}
                WORKING_DIRECTORY "${WORKING_DIRECTORY}"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code STREQUAL "${EXPECT_CODE}")
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_CODE}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED STDERR_REGEX AND NOT err MATCHES "${STDERR_REGEX}")
  message(FATAL_ERROR "stderr does not match '${STDERR_REGEX}':\n${err}")
endif()
if(DEFINED STDOUT_REGEX AND NOT out MATCHES "${STDOUT_REGEX}")
  message(FATAL_ERROR "stdout does not match '${STDOUT_REGEX}':\n${out}")
endif()
if(DEFINED EXPECTED_STDOUT)
  file(READ "${EXPECTED_STDOUT}" expected)
  if(NOT out STREQUAL expected)
    string(LENGTH "${out}" got_length)
    string(LENGTH "${expected}" expected_length)
    message(FATAL_ERROR "stdout differs from ${EXPECTED_STDOUT} (${got_length} vs ${expected_length} bytes).\n"
                        "Regenerate on purpose with: camanim ${ARGS} > ${EXPECTED_STDOUT}\nstdout:\n${out}")
  endif()
endif()
string(REGEX MATCHALL "\n" newlines "${err}")
list(LENGTH newlines error_lines)
if(DEFINED ONE_LINE_ERROR AND NOT error_lines EQUAL 1)
  message(FATAL_ERROR "expected exactly one line on stderr, got ${error_lines}:\n${err}")
endif()
