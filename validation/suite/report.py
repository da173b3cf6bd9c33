"""report.md: the suite's results as tables, with the plots the suite made (PNG files beside it)."""
import collections


def fmt(v):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "**no**"
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def write(out, summary):
    runs_date = f" (runs of {summary['date_of_runs']}, analysed again)" if summary.get("date_of_runs") else ""
    lines = [f"# Validation suite `{summary['suite']}`", "",
             f"- date: {summary['date']}{runs_date}; machine: {summary['machine']['cores']} cores, "
             f"{summary['machine']['cpu']}",
             f"- command: `{summary['command']}`; wall time {summary['wall_seconds']:.0f} s",
             f"- codes: {', '.join(summary['codes'])}; processes per run: {summary['processes']}",
             f"- **{'all results pass' if summary['passed'] else 'some results fail'}** "
             f"({sum(r['pass'] for r in summary['results'])} of {len(summary['results'])})", ""]
    for text in summary.get("findings", []):
        lines += [text, ""]
    for png in summary.get("plots", []):
        lines += [f"![{png}]({png})", ""]
    lines += ["## Results", "", "| case | code | metric | value | reference | rel. error | tolerance | pass |",
              "|---|---|---|---|---|---|---|---|"]
    for r in summary["results"]:
        lines.append(f"| {r['case']} | {r['code']} | {r['metric']} | {fmt(r['value'])} | {fmt(r['reference'])} | "
                     f"{fmt(r.get('relative_error'))} | {fmt(r['tolerance'])} | {fmt(r['pass'])} |")
    errors = [r for r in summary["results"] if r.get("error")]
    if errors:
        lines += ["", "## Failed runs", ""]
        for r in errors:
            lines += [f"- {r['case']} / {r['code']}:", "```", r["error"], "```"]
    walls = collections.defaultdict(list)
    for run in summary.get("runs", []):
        if run.get("wall") is not None:  # a failed run has no wall time
            walls[run["code"]].append(run["wall"])
    lines += ["", "## Wall times (start-up and output included)", "", "| code | runs | total s | mean s |", "|---|---|---|---|"]
    for code, w in walls.items():
        lines.append(f"| {code} | {len(w)} | {sum(w):.1f} | {sum(w) / len(w):.1f} |")
    (out / "report.md").write_text("\n".join(lines) + "\n")
