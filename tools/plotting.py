"""What the report scripts share: matplotlib set up for files that do not change from run to run,
and figures written as PNG and SVG beside their place, then moved there."""

import os
import sys


def pyplot(needed_by):
    """matplotlib.pyplot drawing to files; exits with autoscan's one-line error without it."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        # The same inputs give the same files: SVG ids from a fixed salt, no dates in metadata.
        matplotlib.rcParams["svg.hashsalt"] = "autoscan"
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit(f"autoscan: error: {needed_by} needs matplotlib: install python3-matplotlib "
                 "(bash tools/setup.sh does)")
    return plt


def save(plt, fig, folder, stem):
    """fig as FOLDER/STEM.png and .svg, each written to a hidden name and renamed; closes it."""
    for extension in ("png", "svg"):
        partial = os.path.join(folder, f".partial-{stem}.{extension}")
        metadata = {"Date": None} if extension == "svg" else {}
        fig.savefig(partial, dpi=110, format=extension, metadata=metadata)
        os.replace(partial, os.path.join(folder, f"{stem}.{extension}"))
    plt.close(fig)
