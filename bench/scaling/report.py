"""The scaling benchmark's report: the Markdown table, the fitted log-log exponents and the
plot (docs/img/scaling.png), from target/scaling/results.json (bench/scaling/run.py)."""

import math
import os

FAMILY_LABEL = {
    "unicycles": "unicycles (degree 2)",
    "cars": "cars (degree 3)",
    "trailers": "two-trailer robots (degree 4)",
    "dense": "unicycles, dense x = M z",
}
ORDER = ["unicycles", "cars", "trailers", "dense"]
COLOR = {"unicycles": "tab:blue", "cars": "tab:orange", "trailers": "tab:green", "dense": "tab:red"}

# What each exponent is fitted to: (label, value of a row).
MEASURES = [
    ("expansion, optimised", lambda r: r["expand"]["total_ms"]),
    ("expansion, opt-level 0", lambda r: r["expand"]["total_opt0_ms"]),
    ("release build", lambda r: r["release_s"]),
    ("debug check", lambda r: r["check_s"]),
    ("expanded tokens", lambda r: r["expand"]["tokens_bytes"]),
    ("machine code", lambda r: r["machine_code_bytes"]),
    ("liestab a(x)", lambda r: r["eval"]["liestab_a_ns"]),
    ("liestab a(x), runtime block LU", lambda r: r["eval"].get("liestab_a_general_ns", 0)),
    ("liestab a(x), instructions", lambda r: r["eval"].get("l_a_instructions", 0)),
    ("CasADi a(x), instructions", lambda r: r["eval"].get("c_a_instructions", 0)),
    ("CasADi a(x)", lambda r: r["eval"]["casadi_a_ns"]),
    ("liestab F(x)", lambda r: r["eval"]["liestab_F_ns"]),
    ("CasADi F(x)", lambda r: r["eval"]["casadi_F_ns"]),
    ("CasADi C source", lambda r: r["casadi_c_bytes"]),
    ("CasADi gcc -O3", lambda r: r["casadi_gcc_s"]),
    ("liestab controller build", lambda r: r["eval"].get("controller_build_ms", 0)),
]


def slope(points):
    """Least-squares slope of log y against log n."""
    if len(points) < 2:
        return float("nan")
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(y) for _, y in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def by_family(rows):
    out = {}
    for r in sorted(rows, key=lambda r: (ORDER.index(r["family"]), r["n"])):
        out.setdefault(r["family"], []).append(r)
    return out


def run_ratios(r, num="liestab_a_ns", den="casadi_a_ns"):
    """The ratio of each harness run (both sides timed in the same run), over the runs."""
    runs = r.get("eval_all", {})
    return [a / b for a, b in zip(runs.get(num, []), runs.get(den, []))]


def spread(r, key):
    """(largest - least) / least of one function's times over the harness runs."""
    v = r.get("eval_all", {}).get(key, [])
    return (max(v) - min(v)) / min(v) if len(v) > 1 else float("nan")


def cpu_model():
    import subprocess

    try:
        out = subprocess.check_output(["lscpu"], text=True, env={"LC_ALL": "C"})
    except (OSError, subprocess.CalledProcessError):
        return "unknown CPU"
    for line in out.splitlines():
        if line.startswith("Model name:"):
            return line.split(":", 1)[1].strip()
    return "unknown CPU"


def table(rows):
    head = ("| family | n | expansion (ms): optimised / opt-level 0 | release build (s) | "
            "debug check (s) | expanded tokens (KB) | machine code (KB) | "
            "liestab a(x) (ns): emitted solve / runtime LU | CasADi a(x) (ns) | **ratio** | "
            "ratio over runs | "
            "instructions: liestab / CasADi | ratio | F(x) (ns): liestab / CasADi | "
            "max diff a(x) |")
    lines = [head, "|" + "---|" * head.count(" |")]
    for family, rs in by_family(rows).items():
        for r in rs:
            e, v = r["expand"], r["eval"]
            emitted = f"{v['liestab_a_ns']:.0f}" if e["fused"] else "-"
            general = v.get("liestab_a_general_ns", float("nan"))
            best = v["liestab_a_ns"]
            li, ci = v.get("l_a_instructions", float("nan")), v.get("c_a_instructions", float("nan"))
            rr = run_ratios(r)
            ratio_range = (f"{min(rr):.2f} to {max(rr):.2f} ({len(rr)})" if len(rr) > 1
                           else "-")
            lines.append(
                f"| {family} | {r['n']} | {e['total_ms']:.1f} / {e['total_opt0_ms']:.0f} | "
                f"{r['release_s']:.1f} | {r['check_s']:.1f} | {e['tokens_bytes'] / 1e3:.0f} | "
                f"{r['machine_code_bytes'] / 1e3:.0f} | {emitted} / {general:.0f} | "
                f"{v['casadi_a_ns']:.0f} | **{best / v['casadi_a_ns']:.2f}** | {ratio_range} | "
                f"{li:.0f} / {ci:.0f} | {li / ci:.2f} | "
                f"{v['liestab_F_ns']:.0f} / {v['casadi_F_ns']:.0f} | "
                f"{max(v['max_abs_diff_a'], v.get('max_abs_diff_a_general', 0)):.1e} |")
    return "\n".join(lines)


def repeats(rows):
    """Per row: how many harness runs, each side's spread over them, the load averages."""
    head = ("| family | n | runs | liestab a(x) spread | CasADi a(x) spread | ratio: least run / "
            "largest run | 1-min load during the runs |")
    lines = [head, "|" + "---|" * head.count(" |")]
    for family, rs in by_family(rows).items():
        for r in rs:
            rr = run_ratios(r)
            loads = [l[0] for l in r.get("eval_load", [])]
            lines.append(
                f"| {family} | {r['n']} | {len(rr)} | {100 * spread(r, 'liestab_a_ns'):.0f}% | "
                f"{100 * spread(r, 'casadi_a_ns'):.0f}% | "
                f"{min(rr):.2f} / {max(rr):.2f} | "
                f"{min(loads):.1f} to {max(loads):.1f} |")
    return "\n".join(lines)


def exponents(rows, min_n=6):
    fams = [f for f in ORDER if f in by_family(rows)]
    head = "| measure | " + " | ".join(fams) + " |"
    lines = [head, "|" + "---|" * (len(fams) + 1)]
    groups = by_family(rows)
    for label, value in MEASURES:
        cells = []
        for f in fams:
            pts = [(r["n"], value(r)) for r in groups[f] if r["n"] >= min_n and value(r) > 0]
            last = pts[-2:]
            cells.append(f"{slope(pts):.2f} (last step {slope(last):.2f})")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot(rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups = by_family(rows)
    fig, axes = plt.subplots(2, 2, figsize=(12, 9))
    panels = [
        (axes[0][0], "a(x) = F(x)^-1 (x* - x), ns per evaluation",
         [("liestab", "-", "o", lambda r: r["eval"]["liestab_a_ns"]),
          ("liestab, runtime block LU", "-.", "x", lambda r: r["eval"].get("liestab_a_general_ns", math.nan)),
          ("CasADi C", "--", "s", lambda r: r["eval"]["casadi_a_ns"])]),
        (axes[0][1], "compile time, s",
         [("release build", "-", "o", lambda r: r["release_s"]),
          ("expansion (opt-level 0)", ":", "^", lambda r: r["expand"]["total_opt0_ms"] / 1e3),
          ("CasADi gcc -O3", "--", "s", lambda r: r["casadi_gcc_s"])]),
        (axes[1][0], "code size, bytes",
         [("liestab machine code", "-", "o", lambda r: r["machine_code_bytes"]),
          ("liestab expanded tokens", ":", "^", lambda r: r["expand"]["tokens_bytes"]),
          ("CasADi C source", "--", "s", lambda r: r["casadi_c_bytes"])]),
    ]
    for ax, title, series in panels:
        for f, rs in groups.items():
            ns = [r["n"] for r in rs]
            for label, ls, mk, value in series:
                ax.plot(ns, [value(r) for r in rs], ls, marker=mk, color=COLOR[f],
                        label=f"{FAMILY_LABEL[f]}: {label}", markersize=4)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(title)
        ax.set_xlabel("states n")
        ax.grid(True, which="both", alpha=0.3)
    axes[1][0].legend(fontsize=6, loc="upper left")
    axes[0][0].legend(fontsize=6, loc="upper left")
    axes[0][1].legend(fontsize=6, loc="upper left")
    ax = axes[1][1]
    for f, rs in groups.items():
        ax.plot([r["n"] for r in rs], [r["eval"]["liestab_a_ns"] / r["eval"]["casadi_a_ns"] for r in rs],
                "-o", color=COLOR[f], label=FAMILY_LABEL[f] + ": a(x)", markersize=4)
        counted = [r for r in rs if "l_a_instructions" in r["eval"]]
        ax.plot([r["n"] for r in counted],
                [r["eval"]["l_a_instructions"] / r["eval"]["c_a_instructions"] for r in counted],
                ":^", color=COLOR[f], label=FAMILY_LABEL[f] + ": a(x), instructions", markersize=4)
    ax.axhline(0.5, color="gray", ls="--", lw=1, label="goal 0.5")
    ax.axhline(1.0, color="black", lw=0.6)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_title("liestab / CasADi per evaluation of a(x): time and instructions")
    ax.set_xlabel("states n")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6)
    fig.suptitle(f"liestab against CasADi as systems grow ({cpu_model()}, shared 2-core machine)")
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=110)


def main(rows, plot_path):
    if not rows:
        print("no results yet")
        return
    print(table(rows))
    print()
    print("Repeated harness runs (times: least of the runs; spread (largest - least) / least):")
    print()
    print(repeats(rows))
    print()
    print("Fitted log-log exponents (sizes n >= 6; in brackets the slope between the two largest):")
    print()
    print(exponents(rows))
    plot(rows, plot_path)
    print(f"\nplot: {plot_path}")
