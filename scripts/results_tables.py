"""Statistics and Markdown tables shared by the renderers of docs/RESULTS.md (scripts/render_results.py):
the runs' in-band rules, medians with interquartile ranges, McNemar's exact test on paired
outcomes, Wilcoxon's signed-rank test on paired numbers, Clopper-Pearson intervals (scipy.stats)."""
import math
import warnings

from scipy import stats


def number(v):
    try:
        x = float(v)
    except (TypeError, ValueError):
        return math.nan
    return x


def median_iqr(xs, digits):
    xs = sorted(x for x in xs if not math.isnan(x))
    if not xs:
        return "—"
    q = stats.mstats.mquantiles(xs, prob=[0.25, 0.5, 0.75], alphap=1, betap=1)
    f = f"{{:.{digits}f}}"
    return f"{f.format(q[1])} ({f.format(q[0])}–{f.format(q[2])})"


def p_text(p):
    if p is None or math.isnan(p):
        return "—"
    return f"{p:.2g}" if p >= 0.001 else f"{p:.1e}"


def mcnemar(ref, cur):
    """Exact McNemar on paired booleans: (fixed, lost, p)."""
    fixed = sum(1 for a, b in zip(ref, cur) if not a and b)
    lost = sum(1 for a, b in zip(ref, cur) if a and not b)
    n = fixed + lost
    p = 1.0 if n == 0 else min(1.0, 2 * stats.binom.cdf(min(fixed, lost), n, 0.5))
    return fixed, lost, p


def wilcoxon(ref, cur):
    """Wilcoxon's signed-rank test on the pairs' differences (zeros dropped; normal
    approximation with ties, as scipy does for them)."""
    d = [b - a for a, b in zip(ref, cur) if not (math.isnan(a) or math.isnan(b)) and b != a]
    if not d:
        return 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return stats.wilcoxon(d).pvalue


def clopper_pearson(k, n):
    """The 95% Clopper-Pearson interval of k successes in n."""
    if n == 0:
        return math.nan, math.nan
    lo = 0.0 if k == 0 else stats.beta.ppf(0.025, k, n - k + 1)
    hi = 1.0 if k == n else stats.beta.ppf(0.975, k + 1, n - k)
    return lo, hi


def table(head, rows):
    return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)] + ["| " + " | ".join(r) + " |" for r in rows]


def learn_in_band(row):
    """A learn run passes: the mean |error| of its last 20 iterations within 0.05 BL/s."""
    return number(row.get("mean_abs_error_last_20")) <= 0.05


def segments_in_band(targets):
    """Every reference segment's last third within 0.05 BL/s of its target (a run's in_band)."""
    def rule(row):
        return all(abs(number(row.get(f"segment{k + 1}.mean_speed_bl_s")) - t) <= 0.05 for k, t in enumerate(targets))
    return rule


track_in_band = segments_in_band([0.71, 0.57, 0.71])  # track 0.71 -> 0.57 -> 0.71 BL/s
