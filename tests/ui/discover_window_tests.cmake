# Lists the test functions of a window suite (a QtTest executable) and writes a ctest file
# with one test per function, each run alone under its own X server:
#   xvfb-run -n SERVER -a -s "-noreset -screen 0 …" EXECUTABLE FUNCTION
# (-noreset: tests/CMakeLists.txt says why).
# Run after the executable is built (smarm_window_suite in tests/CMakeLists.txt), so a new
# test function becomes a ctest of its own at the next build, with no CMake edit.
#
# -D TEST_EXECUTABLE=…  the suite
# -D CTEST_FILE=…       the ctest file to write
# -D PREFIX=…           the tests' names are PREFIX + FUNCTION (ui.workbench.)
# -D XVFB_RUN=…         xvfb-run
# -D SCREEN=…           Xvfb's screen (1600x1000x24)
# -D SERVER_BASE=N      the suite's first display number: the function k of the suite starts
#                       looking for a free display at N + k (xvfb-run -n N+k -a), so that tests
#                       run at once (ctest -j) do not race for the same one
# -D LABELS=a,b         labels of every test
# -D SLOW=f,g           functions that also get the label slow (each must exist)
# -D TIMEOUT=s          ctest's timeout of each test
# -D WORKING_DIRECTORY=…

cmake_minimum_required(VERSION 3.25)

foreach(var TEST_EXECUTABLE CTEST_FILE PREFIX XVFB_RUN SCREEN SERVER_BASE LABELS TIMEOUT
            WORKING_DIRECTORY)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "discover_window_tests.cmake: -D ${var}=… is missing")
  endif()
endforeach()
string(REPLACE "," ";" labels "${LABELS}")
string(REPLACE "," ";" slow "${SLOW}")

# QtTest's -functions lists the functions without running any; QTEST_MAIN makes a
# QApplication first, which the offscreen platform gives without a display.
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ${TEST_EXECUTABLE} -functions
  WORKING_DIRECTORY ${WORKING_DIRECTORY}
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  RESULT_VARIABLE status
  TIMEOUT 60)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} -functions failed (${status}):\n${out}${err}")
endif()

string(REPLACE "\n" ";" lines "${out}")
set(functions "")
foreach(line IN LISTS lines)
  string(STRIP "${line}" line)
  if(line STREQUAL "")
    continue()
  endif()
  if(NOT line MATCHES "^([A-Za-z_][A-Za-z0-9_]*)\\(\\)$")
    message(FATAL_ERROR "${TEST_EXECUTABLE} -functions: not a test function: \"${line}\"")
  endif()
  list(APPEND functions "${CMAKE_MATCH_1}")
endforeach()
list(LENGTH functions count)
if(count EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} -functions listed no test function")
endif()
if(count GREATER 100)
  message(FATAL_ERROR "${TEST_EXECUTABLE}: ${count} functions, more than the 100 display "
                      "numbers a suite has (SERVER_BASE in tests/CMakeLists.txt)")
endif()
foreach(name IN LISTS slow)
  if(NOT name IN_LIST functions)
    message(FATAL_ERROR "${TEST_EXECUTABLE}: SLOW names ${name}, which is not a test function")
  endif()
endforeach()

set(text "# Written by tests/ui/discover_window_tests.cmake from ${TEST_EXECUTABLE} -functions\n")
set(k 0)
foreach(name IN LISTS functions)
  math(EXPR server "${SERVER_BASE} + ${k}")
  set(test_labels ${labels})
  if(name IN_LIST slow)
    list(APPEND test_labels slow)
  endif()
  string(APPEND text
    "add_test([==[${PREFIX}${name}]==] [==[${XVFB_RUN}]==] -n ${server} -a "
    "-s [==[-noreset -screen 0 ${SCREEN}]==] [==[${TEST_EXECUTABLE}]==] [==[${name}]==])\n"
    "set_tests_properties([==[${PREFIX}${name}]==] PROPERTIES LABELS [==[${test_labels}]==] "
    "TIMEOUT ${TIMEOUT} WORKING_DIRECTORY [==[${WORKING_DIRECTORY}]==] "
    "SKIP_REGULAR_EXPRESSION [==[SKIP   : ]==])\n")
  math(EXPR k "${k} + 1")
endforeach()
file(WRITE "${CTEST_FILE}" "${text}")
