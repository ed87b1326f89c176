kind: moments
name: small
robots: [{robot: planar-2, label: p2, limits_deg: [-45, 45]}, ../../configs/robots/planar-3-half.yaml]
orders: [2, 3]
backends: [exact, {name: monte-carlo, samples: [100, 1e3], sampler: sobol}, cut:4, {name: convolution, cells: 8}]
repetitions: 2
seed: 5
