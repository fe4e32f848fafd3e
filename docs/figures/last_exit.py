"""Figure of docs/proofs.md, "The last-exit algorithm": ``python docs/figures/last_exit.py [OUT.png]``.

Left: the relaxed step 6(b) at separation 2√2 — the blocker C joins at B (|Bτ| = 2r) and travels [B, P], the part
of γ_j before its last exit P, where another agent D may stand (here D is 2√2 from C and τ, and 2r from [P, τ], yet
within 2r of [C, B]).  Right: last-exit joins at P itself; the move [C, P] is Lemma 2's segment, and the cost
detour [E, C] from the entry point E is at most 2r long (Lemma 5).
"""

import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

S = 2 * math.sqrt(2)


def panel(ax, title, rule):
    A, E = (0.0, 0.0), (2.0, 0.0)
    d, th = 1.209, 1.0182  # the worst configuration the float scan found for the relaxed rule at 2√2
    P = (d, 0.0)
    C = (d + 2 * math.cos(th), 2 * math.sin(th))
    D = (2.9113, -1.0498)
    ax.add_patch(Circle(A, 2, fill=False, ls="--", color="0.5"))
    ax.add_patch(Circle(A, S, fill=False, ls=":", color="0.6"))
    ax.add_patch(Circle(C, 2, fill=False, color="tab:green", lw=0.8))
    ax.add_patch(Circle(D, 2, fill=False, color="tab:red", lw=0.8))
    ax.plot([5.2, 0], [0, 0], color="0.3", lw=1.2)
    ax.annotate("γ_j", (4.6, 0.1), color="0.3")
    if rule == "relaxed":
        ax.plot([C[0], E[0], A[0]], [C[1], E[1], A[1]], color="tab:red", lw=2.5, label="move C → B → τ (6(b))")
        ax.annotate("B", E, xytext=(E[0] + 0.05, E[1] + 0.15))
    else:
        ax.plot([C[0], P[0], A[0]], [C[1], P[1], A[1]], color="tab:blue", lw=2.5, label="move C → P → τ (last exit)")
        ax.plot([E[0], C[0]], [E[1], C[1]], color="tab:orange", lw=1.5, ls="--", label="cost detour E → C (Lemma 5)")
        ax.annotate("E", E, xytext=(E[0] + 0.05, E[1] - 0.35))
    for p, n in ((A, "τ = A"), (P, "P"), (C, "C = s_i"), (D, "D")):
        ax.plot(*p, "ko", ms=3)
        ax.annotate(n, p, xytext=(p[0] + 0.08, p[1] + 0.12))
    ax.set_title(title, fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlim(-2.4, 5.4)
    ax.set_ylim(-3.4, 4.2)
    ax.legend(loc="lower left", fontsize=7)
    ax.tick_params(labelsize=7)


def main(out="last_exit.png"):
    fig, axes = plt.subplots(1, 2, figsize=(9, 4.4))
    panel(axes[0], "relaxed 6(b) at 2√2: [C, B] passes within 2r of D", "relaxed")
    panel(axes[1], "last-exit: join at P; |EC| ≤ 2r (Lemma 5)", "last-exit")
    fig.tight_layout()
    fig.savefig(out, dpi=72)
    from PIL import Image  # matplotlib's own dependency: a 16-colour palette keeps the committed file small

    Image.open(out).convert("RGB").quantize(colors=16).save(out, optimize=True)


if __name__ == "__main__":
    main(*sys.argv[1:])
