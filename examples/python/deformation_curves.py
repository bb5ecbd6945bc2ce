"""D(Ω) of a capsule for three membrane laws along the steady branch, with the fold Ω_c
(the burst) marked where there is one: the strain-softening neo-Hookean and Mooney laws fold,
the strain-hardening Skalak law does not.

Run:  python examples/python/deformation_curves.py [output.png]
(needs `pip install ./crates/capsim-py matplotlib`; about ten seconds on two cores).
"""

import sys

import matplotlib

matplotlib.use("Agg")  # headless: write the file, open no window
import matplotlib.pyplot as plt  # noqa: E402

import capsim  # noqa: E402

LAWS = [
    ("neo-Hookean", dict(law="neo-hookean")),
    ("Mooney ψ' = 1", dict(law="mooney", psi=1.0)),
    ("Skalak C = 1", dict(law="skalak", skalak_c=1.0)),
]


def main(path="deformation_curves.png", nodes=16):
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for label, law in LAWS:
        branch = capsim.Problem(nodes=nodes, **law).branch(stability=False)
        table = branch.table
        line, = ax.plot(table["ca"], table["deformation"], label=label)
        fold = branch.fold
        if fold is not None:
            ax.plot(fold["ca"], fold["deformation"], "o", color=line.get_color())
            print(f"{label:14s} Ω_c = {fold['ca']:.6f}, D = {fold['deformation']:.4f}")
        else:  # strain-hardening: no burst
            print(f"{label:14s} no fold up to Ω = {table['ca'].max():.3f} ({branch.end})")
    ax.set_xlabel("Ω = μGd/E_s")
    ax.set_ylabel("D")
    ax.set_title(f"Sphere in elongational flow (N = {nodes}); dots: the fold Ω_c")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


if __name__ == "__main__":
    main(*sys.argv[1:2])
