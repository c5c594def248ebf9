# Information types (Def. 3.2.1): label -> number of referents.
F_G: 1   # global position of an entity
F_R: 2   # relative position: F_R(a, b) = position of a relative to b
F_A: 1   # range information around an entity (obstacle avoidance)
F_M: 0   # global map
F_B: 2   # bumper contact: F_B(box, robot)
F_T: 2   # torque a robot exerts on a box: F_T(box, robot)
F_I: 1   # instantaneous (net) torque on a box
F_O: 1   # geometry of an entity
