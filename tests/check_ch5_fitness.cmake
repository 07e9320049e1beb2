# Runs a chapter 5 evolution and recomputes its fitness from what it wrote
# (tools/check_ch5_fitness.py), requiring both kinds of step: processing and judgment_cycle.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${GNPLAB} run ${SOURCE_DIR}/scenarios/ch5_gnp_fuzzy_rl_no_hill_climbing.yaml --seed 3
                        --out ${WORK_DIR} --quiet RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the evolution failed (${status})")
endif()
execute_process(COMMAND ${PYTHON} ${SOURCE_DIR}/tools/check_ch5_fitness.py --expect-kinds processing,judgment_cycle ${WORK_DIR}
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the recomputed fitness differs, or a kind of step is missing (${status})")
endif()
