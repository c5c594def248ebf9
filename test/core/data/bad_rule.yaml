types: {F_G: 1, F_R: 2}
robot:
  id: r
  rules:
    - "F_G(X) + F_R(Y, X) => F_G(Y) iOR F_G(X)"
require: ["F_G(local)"]
