"""Print the worst absolute and relative deviation from MFeval 4.0.0, per output column, for every reference case.

Run: python tests/parity_report.py
"""

from __future__ import annotations

from mfeval_reference import cases, evaluate, worst_per_column


def main() -> None:
    for case in cases():
        ours = evaluate(case)
        print(f"\n{case.file}  useMode {case.mode}  ({len(case.groups)} rows)")
        print(f"  {'column':<8} {'worst |abs|':>12} {'worst rel':>12}  row  group")
        for name, (worst_abs, worst_rel, row) in worst_per_column(case, ours).items():
            group = case.groups[row] if case.groups else "-"
            print(f"  {name:<8} {worst_abs:>12.3g} {worst_rel:>12.3g} {row:>4}  {group}")


if __name__ == "__main__":
    main()
