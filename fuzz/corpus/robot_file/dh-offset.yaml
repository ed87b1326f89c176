name: wrist
convention: dh
joints:
  - {d: 0.1, a: 0.2, alpha: -90, offset: 15, limits: [-170, 170]}
  - {d: 0, a: 0.3, alpha: 0}
tool: [0, 0, 0.05]
