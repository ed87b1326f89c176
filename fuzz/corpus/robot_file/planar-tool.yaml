name: arm
convention: planar
joints:
  - {length: 0.5, limits: [-90, 90], distribution: {type: uniform}}
  - {length: 0.25, limits: [-45.5, 120]}
tool: [0.1, 0.0]
