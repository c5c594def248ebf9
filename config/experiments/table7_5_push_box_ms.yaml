description: Table 7.5 row 3 - push-box-to-goal with the MS requiring {F_G(local), F_G(box), F_G(goal)} (dissertation 36/20/9).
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
    - name: push-box-to-goal
      implementations:
        # F_B (bumper) is left out, as in the text: only bumpers can give it.
        - {name: push-box-global, requires: ["F_G(local)", "F_G(box)", "F_G(goal)"]}
        - {name: push-box-relative, requires: ["F_R(box, local)", "F_R(goal, local)"]}
ms_class: push-box-to-goal
require: ["F_G(local)", "F_G(box)", "F_G(goal)"]
