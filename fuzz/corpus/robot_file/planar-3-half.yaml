# A planar 3-link arm (1/3 m links) with joint limits ±90°.
name: planar-3-half
convention: planar
joints:
  - {length: 0.3333333333333333, limits: [-90, 90]}
  - {length: 0.3333333333333333, limits: [-90, 90]}
  - {length: 0.3333333333333333, limits: [-90, 90]}
