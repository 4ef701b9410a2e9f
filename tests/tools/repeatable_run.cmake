# Runs the same lock-step guided tour twice and fails unless the two traces are identical
# (the engine's threads must not decide what the robot does).
# cmake -DCLI=... -DOUT=dir -P repeatable_run.cmake
foreach(run a b)
  execute_process(COMMAND ${CLI} simulate --world museum --ham --duration 140 --trace ${OUT}/trace_${run}.csv
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "simulate (run ${run}) failed: ${rc}")
  endif()
endforeach()
file(SHA256 ${OUT}/trace_a.csv a)
file(SHA256 ${OUT}/trace_b.csv b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "two runs of the same tour differ: ${OUT}/trace_a.csv, ${OUT}/trace_b.csv")
endif()
file(STRINGS ${OUT}/trace_a.csv rows)
list(LENGTH rows n)
message(STATUS "identical traces, ${n} rows")
