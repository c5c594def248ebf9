description: Table 7.5 row 2 - goto-relative with a kernel of its approximated MinIIS, F_R(goal, local) (dissertation 31/15/15).
types: ../types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
objects: [goal, box]
# The default reading of the Generality Imposition constraint (docs/solution_counts.md).
reasoning: {generality: positional, gi_scope: any_rps, gi_target: output}
robot:
  id: nav
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
    - {name: gps, yields: ["F_G(local)"]}
  rules_file: ../rules/table3_1.rules   # all RPSs of Table 3.1, as in Sec. 7.2.1
  ms_classes:
    - name: goto-relative
      implementations:
        - {name: goto-relative-global, requires: ["F_G(local)", "F_G(goal)"]}
        - {name: goto-relative-overhead, requires: ["F_R(X, local)", "F_R(X, goal)"]}
ms_class: goto-relative
use_min_iis: true
