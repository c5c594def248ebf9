# CTest script for iq_feasible (Table 7.17): run with -DIQ_FEASIBLE=<exe> -DSCENARIO=<yaml> -DOUT=<json>.
# Checks the capability-only count of two-robot coalitions of config/scenarios/table7_17_1.yaml
# (4 followers, 8 leaders: every {follower, leader} pair, 4 x 8 = 32; no {follower, follower}), and
# that a missing scenario gives exit status 2 with a message naming the file.
execute_process(COMMAND ${IQ_FEASIBLE} ${SCENARIO} --max-size 2 --out ${OUT}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "iq_feasible failed (${rc}): ${err}")
endif()
file(READ ${OUT} json)
string(JSON team_two GET "${json}" team feasible_two_coalitions)
string(JSON team_any GET "${json}" team feasible_coalitions)
string(JSON r1_two GET "${json}" followers r1 feasible_two_coalitions)
if(NOT team_two EQUAL 32 OR NOT team_any EQUAL 32 OR NOT r1_two EQUAL 8)
  message(FATAL_ERROR "expected 32 two-robot coalitions (8 for r1), got team ${team_two}/${team_any}, r1 ${r1_two}")
endif()
execute_process(COMMAND ${IQ_FEASIBLE} /nonexistent/table7_17_x.yaml
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "/nonexistent/table7_17_x.yaml")
  message(FATAL_ERROR "bad input: expected exit 2 naming the file, got ${rc}: ${err}")
endif()
