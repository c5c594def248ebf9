description: >
  Table 7.2 of Zhang 2012: the navigation robot with a fiducial, a laser and a GPS sensor,
  requiring F_G(local); F_G(goal) and F_M are given a priori. Table 7.2 uses no
  conversion of two global positions, so RPS 4 of Table 3.1 is not among its rules.
types: ../types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
robot:
  id: nav
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
    - {name: gps, yields: ["F_G(local)"]}
  rules_file: ../rules/table3_1_no_rps4.rules
  a_priori: ["F_G(goal)", "F_M"]
require: ["F_G(local)"]
# Table 7.2 comes out under the literal reading of the Generality Imposition constraint: the same
# RPS may not convert instances of the same type that are less or equally general (Def. 3.2.3,
# position by position) upstream. The default reading gives 7 (docs/solution_counts.md).
reasoning: {generality: positional, gi_scope: same_rps, gi_target: inputs}
