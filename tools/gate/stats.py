"""The rank statistics of the time-mode gate (docs/gate.md, "Paired time mode", "Unpaired time
mode"): the Mann-Whitney U test, the Wilcoxon signed-rank test, the Hodges-Lehmann estimate and
robust spreads. Pure functions of lists of numbers; checked against enumeration and scipy
(tests/gate/test_gate.py).
"""

import math


def median(values):
    ordered = sorted(values)
    n = len(ordered)
    return ordered[n // 2] if n % 2 else 0.5 * (ordered[n // 2 - 1] + ordered[n // 2])



def u_statistic(x, y):
    return sum(1.0 if a > b else 0.5 if a == b else 0.0 for a in x for b in y)


def exact_u_counts(n, m):
    """counts[u] = the number of the C(n+m, n) orderings of two untied samples with U = u."""
    table = {(0, j): [1] for j in range(m + 1)}
    for i in range(1, n + 1):
        table[(i, 0)] = [1]
        for j in range(1, m + 1):
            with_x_last, with_y_last = table[(i - 1, j)], table[(i, j - 1)]
            counts = [0] * (i * j + 1)
            for u, ways in enumerate(with_x_last):  # the largest value is an x: it beats all j y's
                counts[u + j] += ways
            for u, ways in enumerate(with_y_last):
                counts[u] += ways
            table[(i, j)] = counts
    return table[(n, m)]


def mann_whitney(x, y):
    """Two-sided p-value of the Mann-Whitney U test; None when it cannot be computed.

    Exact (the distribution of U by recursion) when there are no ties and n + m <= 40, else the
    normal approximation with tie and continuity corrections (as scipy.stats.mannwhitneyu).
    """
    n, m = len(x), len(y)
    if n < 2 or m < 2:
        return None
    u = u_statistic(x, y)
    pooled = sorted(x + y)
    tied = len(set(pooled)) < len(pooled)
    if not tied and n + m <= 40:
        counts = exact_u_counts(n, m)
        upper = int(max(u, n * m - u))
        return min(1.0, 2.0 * sum(counts[upper:]) / sum(counts))
    ties = {}
    for value in pooled:
        ties[value] = ties.get(value, 0) + 1
    total = n + m
    variance = n * m / 12.0 * ((total + 1) - sum(t ** 3 - t for t in ties.values()) / (total * (total - 1)))
    if variance <= 0:
        return None
    z = (abs(u - n * m / 2.0) - 0.5) / math.sqrt(variance)
    return min(1.0, math.erfc(max(z, 0.0) / math.sqrt(2.0)))


def smallest_p(n, m):
    """The smallest two-sided p-value the exact U test can give for samples of n and m."""
    return min(1.0, 2.0 / math.comb(n + m, n))


def pooled_log_sd(x, y):
    """The pooled standard deviation of log x and log y around their own means (0 without
    degrees of freedom)."""
    squares, freedom = 0.0, 0
    for values in (x, y):
        logs = [math.log(v) for v in values]
        mean = sum(logs) / len(logs)
        squares += sum((v - mean) ** 2 for v in logs)
        freedom += len(logs) - 1
    return math.sqrt(squares / freedom) if freedom > 0 else 0.0


def average_ranks(values):
    """The ranks (1-based) of values, ties sharing their average rank."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    ranks = [0.0] * len(values)
    start = 0
    while start < len(order):
        end = start
        while end + 1 < len(order) and values[order[end + 1]] == values[order[start]]:
            end += 1
        for i in order[start:end + 1]:
            ranks[i] = 0.5 * (start + end) + 1.0
        start = end + 1
    return ranks


def signed_rank(differences):
    """Two-sided p-value of the Wilcoxon signed-rank test that the differences are centred on 0;
    None when none is nonzero.

    Zero differences are dropped (as scipy.stats.wilcoxon's zero_method "wilcox"). Exact (the
    distribution of the positive rank sum W+ by recursion over the ranks) when no two |d| tie and
    at most 30 remain, else the normal approximation with the tie correction of the variance.
    """
    values = [d for d in differences if d != 0]
    n = len(values)
    if n == 0:
        return None
    ranks = average_ranks([abs(d) for d in values])
    w = sum(r for r, d in zip(ranks, values) if d > 0)
    if len(set(abs(d) for d in values)) == n and n <= 30:
        counts = [1]  # counts[s]: the subsets of the ranks 1 .. i summing to s
        for i in range(1, n + 1):
            counts = [a + (counts[s - i] if s >= i else 0) for s, a in enumerate(counts + [0] * i)]
        w = int(round(w))
        return min(1.0, 2.0 * min(sum(counts[:w + 1]), sum(counts[w:])) / 2.0 ** n)
    ties = {}
    for r in ranks:
        ties[r] = ties.get(r, 0) + 1
    variance = n * (n + 1) * (2 * n + 1) / 24.0 - sum(t ** 3 - t for t in ties.values()) / 48.0
    z = (w - n * (n + 1) / 4.0) / math.sqrt(variance)
    return min(1.0, math.erfc(abs(z) / math.sqrt(2.0)))


def hodges_lehmann(values):
    """The Hodges-Lehmann estimate of the centre: the median of the Walsh averages (x_i + x_j) / 2,
    i <= j (the estimate that goes with the signed-rank test)."""
    return median([0.5 * (a + values[j]) for i, a in enumerate(values) for j in range(i, len(values))])


def robust_sd(values):
    """1.4826 times the median absolute deviation: the standard deviation for normal values,
    unmoved by a few pairs a burst of interference hit."""
    centre = median(values)
    return 1.4826 * median([abs(v - centre) for v in values])


