# CTest script for iq_table7_17_summary (Table 7.17): -DSUMMARY=<exe> -DDIR=<scratch dir>.
# Two followers whose agents counted overlapping executable member sets: Exec. must be the
# union of the sets of at least two robots (4: {r1,r3}, {r1,r3,r4}, {r2,r3}, {r1,r2,r3,r4}),
# Exec. n.s.a. those of at most three (3), while the old sums stay in their columns (3 + 3 = 6,
# 2 + 2 = 4). r1's sets come from its log's first coalition event, r2's (no coalition) from
# report.json.
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR}/run/logs)
file(WRITE ${DIR}/run/logs/r1.log
  "[r1] coalition {\"event\":\"coalition\",\"executable\":4,\"executable_upto3\":3,\"feasible\":9,\"feasible_upto3\":5,"
  "\"executable_sets\":[\"r1,\",\"r1,r3,\",\"r1,r3,r4,\",\"r1,r2,r3,r4,\"]}\n")
file(WRITE ${DIR}/run/report.json
  "{\"tasks\":[{\"robot\":\"r1\",\"coalitions\":[{}]},{\"robot\":\"r2\",\"coalitions\":[]}],"
  "\"followers\":{\"r1\":{\"executable_coalitions\":4},"
  "\"r2\":{\"executable_coalitions\":4,\"executable_upto3_coalitions\":3,"
  "\"executable_sets\":[\"r2,\",\"r1,r3,\",\"r2,r3,\",\"r1,r2,r3,r4,\"]}}}\n")
file(WRITE ${DIR}/feasible.json "{\"team\":{\"feasible_coalitions\":3825,\"feasible_upto3_coalitions\":192,"
  "\"sum_over_followers\":8160,\"sum_over_followers_upto3\":240}}\n")
execute_process(COMMAND ${SUMMARY} ${DIR}/run --feasible ${DIR}/feasible.json --out ${DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "iq_table7_17_summary failed (${rc}): ${err}")
endif()
file(STRINGS ${DIR}/table7_17.csv rows)
list(GET rows 1 row)
# conf,followers_enabled,followers,exec,feas,exec_nsa,feas_nsa,exec_sum,exec_nsa_sum,...
string(REPLACE "," ";" f "${row}")
list(GET f 1 enabled)
list(GET f 3 exec)
list(GET f 5 exec3)
list(GET f 7 exec_sum)
list(GET f 8 exec3_sum)
if(NOT enabled EQUAL 1 OR NOT exec EQUAL 4 OR NOT exec3 EQUAL 3 OR NOT exec_sum EQUAL 6 OR NOT exec3_sum EQUAL 4)
  message(FATAL_ERROR "expected enabled 1, Exec. 4, n.s.a. 3, sums 6 / 4; got row: ${row}")
endif()
execute_process(COMMAND ${SUMMARY} ${DIR}/nonexistent --feasible ${DIR}/feasible.json --out ${DIR}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "nonexistent/report.json")
  message(FATAL_ERROR "bad input: expected exit 2 naming the file, got ${rc}: ${err}")
endif()
