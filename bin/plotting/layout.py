# Figure layout of bed pictures: panels of the domain's exact aspect, a colorbar, axes frames.
import numpy as np


def grid(s):
    """Cell edges in x and y of the summary's uniform grid."""
    x = np.linspace(s["domainMinX"], s["domainMaxX"], s["gridCellsX"] + 1)
    y = np.linspace(s["domainMinY"], s["domainMaxY"], s["gridCellsY"] + 1)
    return x, y


def centres(s):
    """Cell centres in x and y."""
    x, y = grid(s)
    return 0.5 * (x[1:] + x[:-1]), 0.5 * (y[1:] + y[:-1])


def bed_axes_size(s, long_side=8.0):
    """Inches of one bed panel, domain aspect kept, the longer side long_side."""
    w = s["domainMaxX"] - s["domainMinX"]
    h = s["domainMaxY"] - s["domainMinY"]
    return (long_side * w / h, long_side) if h >= w else (long_side, long_side * h / w)


def bed_figure(plt, s, n, long_side, top_in):
    """n bed panels side by side, each exactly the domain's aspect, and a colorbar axes;
    laid out in inches so no space is wasted (constrained layout cannot do this with
    equal-aspect axes)."""
    pw, ph = bed_axes_size(s, long_side)
    left, gap, bottom, cb_gap, cb_w, right = 0.85, 0.45, 0.65, 0.2, 0.2, 1.0
    width = left + n * pw + (n - 1) * gap + cb_gap + cb_w + right
    height = bottom + ph + top_in
    fig = plt.figure(figsize=(width, height))
    axes = [fig.add_axes([(left + k * (pw + gap)) / width, bottom / height, pw / width,
                          ph / height]) for k in range(n)]
    cax = fig.add_axes([(left + n * pw + (n - 1) * gap + cb_gap) / width, bottom / height,
                        cb_w / width, ph / height])
    return fig, axes, cax


def suptitle(fig, text):
    fig.text(0.5, 1 - 0.12 / fig.get_figheight(), text, ha="center", va="top", fontsize=12)


def frame(ax, s, ylabel=True):
    """Axes limits of the domain, equal aspect, labelled in metres."""
    from matplotlib.ticker import MaxNLocator
    ax.set_xlim(s["domainMinX"], s["domainMaxX"])
    ax.set_ylim(s["domainMinY"], s["domainMaxY"])
    ax.set_aspect("equal")
    ax.xaxis.set_major_locator(MaxNLocator(nbins=max(2, int(ax.get_position().width *
                                                              ax.figure.get_figwidth() / 0.6))))
    ax.set_xlabel("x [m]")
    if ylabel:
        ax.set_ylabel("y [m]")
    else:
        ax.tick_params(labelleft=False)
    for sp in ax.spines.values():
        sp.set_linewidth(1.2)


def as_grid(s, a):
    """A field in grid order as an (ny, nx) array (row = y index)."""
    return a.reshape(s["gridCellsY"], s["gridCellsX"])
