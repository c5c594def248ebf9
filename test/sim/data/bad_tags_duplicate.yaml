family: tag36h11
size: 0.2
tags:
  - {id: 3, entity: r1}
  - {id: 3, entity: r2}
