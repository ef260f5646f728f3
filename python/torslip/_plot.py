"""The fretting map of a sweep's table: the regime (partial or gross slip) and the dissipation at
each point of a two-parameter sweep."""


def fretting_map(table, x, y, path, title=None):
    """Draws table[x] against table[y]: circles where the contact kept a stick zone (partial
    slip), crosses where it slipped all over or kept at most STICK_TOLERANCE of its area in stick
    at some step (gross slip: the table's regime column), coloured by the energy the run
    dissipated; runs that did not finish are grey squares. Writes the figure to `path`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    ran = table[table["status"].isin(["done", "gross_slip"])]
    failed = table[~table.index.isin(ran.index)]
    positive = ran["dissipation"][ran["dissipation"] > 0]
    norm = LogNorm(positive.min(), positive.max()) if len(positive) > 1 else None
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    points = None
    for word, marker, label in (("partial slip", "o", "partial slip"), ("gross slip", "X", "gross slip")):
        part = ran[ran["regime"] == word]
        if len(part):
            points = ax.scatter(part[x], part[y], c=part["dissipation"].clip(lower=positive.min() if len(positive) else None),
                                marker=marker, s=70, cmap="viridis", norm=norm, edgecolors="k", label=label)
    if len(failed):
        ax.scatter(failed[x], failed[y], marker="s", c="0.6", s=50, label="not finished")
    if points is not None:
        fig.colorbar(points, ax=ax, label="dissipation (J)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.set_title(title or "fretting map")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=3, frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
