#!/usr/bin/env python3
"""Draws a workflow's table.csv (gather.py): the density of each case (fraction or solid) per
setting, its mean with the seeds' spread as error bars, beside the papers' figures (the computed
one as a bar, Duriagina 2023's experimental one as a cross); and every run's density against its
seconds.

    plot.py table.csv figure.svg figure.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    table, svg, png = sys.argv[1:4]
    rows = list(csv.DictReader(open(table)))
    means = [r for r in rows if r["kind"] == "mean"]
    runs = [r for r in rows if r["kind"] == "run"]
    cases = sorted({(r["experiment"], r["case"]) for r in means})
    settings = sorted({(r["experiment"], r["setting"]) for r in means})
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.5))
    width = 0.8 / max(1, len(settings) + 1)
    for k, (experiment, setting) in enumerate(settings):
        xs, ys, es = [], [], []
        for i, case in enumerate(cases):
            for r in means:
                if (r["experiment"], r["case"]) == case and r["setting"] == setting and r["experiment"] == experiment:
                    xs.append(i + k * width)
                    ys.append(100 * float(r["density"]))
                    es.append(100 * float(r["sd"]) if r["sd"] else 0)
        ax.bar(xs, ys, width, yerr=es, capsize=3, label=f"{experiment}: {setting}")
    labelled = set()  # each reference named once in the legend

    def once(label):
        if label in labelled: return None
        labelled.add(label)
        return label

    for i, case in enumerate(cases):
        r = next(r for r in means if (r["experiment"], r["case"]) == case)
        if r["reference"]:
            label = "Duriagina 2023 computed" if case[0] == "pour" else "Jiao & Torquato 2011, MRJ"
            ax.bar(i + len(settings) * width, 100 * float(r["reference"]), width, color="0.75", hatch="//",
                   label=once(label))
        if r["reference_experimental"]:
            ax.plot(i + len(settings) * width, 100 * float(r["reference_experimental"]), "kx", markersize=9,
                    label=once("Duriagina 2023 experimental"))
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(cases))])
    ax.set_xticklabels([f"{e}\n{c}" for e, c in cases])
    ax.set_ylabel("density (%)")
    low = min([100 * float(r["density"]) for r in runs] + [100 * float(r["reference"]) for r in means if r["reference"]])
    ax.set_ylim(max(0, low - 10), None)
    ax.legend(fontsize=7)
    for experiment, setting in settings:
        pts = [(float(r["seconds"]), 100 * float(r["density"])) for r in runs
               if r["experiment"] == experiment and r["setting"] == setting]
        bx.scatter([p[0] for p in pts], [p[1] for p in pts], label=f"{experiment}: {setting}", s=14)
    bx.set_xscale("log")
    bx.set_xlabel("seconds")
    bx.set_ylabel("density (%)")
    bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(svg)
    fig.savefig(png, dpi=120)
    print(f"plot.py: {len(runs)} runs -> {svg}, {png}")


if __name__ == "__main__":
    main()
