obstacles:
  - {type: box, center: [0.5, -0.25], size: [0.2, 0.4]}
  - {type: disc, center: [-0.3, 0.3], radius: 0.1}
goal: {center: [0.8, 0.1], radius: 0.05}
