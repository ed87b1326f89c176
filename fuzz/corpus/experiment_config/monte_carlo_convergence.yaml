# How many samples Monte Carlo needs to reach the exact order-4 moments of the UR10e within 1e-3
# (max relative error per order), pseudo-random and Sobol, three seeds each.
kind: moments
name: monte_carlo_convergence
robots: [ur10e]
orders: [4]
backends:
  - exact
  - {name: monte-carlo, sampler: pseudo, samples: [1000000, 4000000, 16000000, 64000000]}
  - {name: monte-carlo, sampler: sobol, samples: [16384, 65536, 262144, 1048576, 4194304]}
repetitions: 3
seed: 1
