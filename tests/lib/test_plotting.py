"""The figure helpers of smallpert.course.plotting draw what their docstrings say."""

import matplotlib

matplotlib.use("Agg")

import numpy as np

from smallpert.course import plotting


def test_root_geometry_marks_the_pair_and_its_modulus():
    lam = complex(-0.08, 0.74)
    _, ax = plotting.new_figure()
    plotting.root_geometry(ax, lam)
    xs, ys = ax.lines[0].get_data()  # the two crosses
    assert np.allclose(xs, [lam.real, lam.real]) and np.allclose(ys, [lam.imag, -lam.imag])
    x, y = ax.lines[1].get_data()  # the radius from the origin to the root: omega_n
    assert np.isclose(np.hypot(x[1], y[1]), abs(lam))
    texts = [t.get_text() for t in ax.texts]
    assert r"$\sigma = -\zeta\omega_n$" in texts and len(texts) == 6


def test_root_path_draws_the_sequence_in_order():
    roots = [complex(-0.5, 0.7), complex(-0.45, 0.5), complex(-0.4, 0.3)]
    _, ax = plotting.new_figure()
    plotting.root_path(ax, roots, title="t")
    x, y = ax.lines[0].get_data()
    assert np.allclose(x, [r.real for r in roots]) and np.allclose(y, [r.imag for r in roots])
    assert ax.get_title() == "t" and ax.get_xlabel() == r"$\sigma$ (1/s)"


def test_state_panels_one_state_per_axis_time_label_on_the_bottom_row():
    t = np.linspace(0.0, 1.0, 5)
    x = np.arange(20.0).reshape(4, 5)
    _, axs = plotting.new_figure(2, 2)
    plotting.state_panels(t, x, ["a", "b", "c", "d"], axs, scale=2.0)
    for k, ax in enumerate(axs.ravel()):
        assert np.allclose(ax.lines[0].get_ydata(), 2.0 * x[k])
        assert ax.get_ylabel() == "abcd"[k]
    assert [ax.get_xlabel() for ax in axs.ravel()] == ["", "", "t (s)", "t (s)"]


def test_tracked_locus_one_line_per_branch_and_a_square_at_the_start():
    branches = np.array([[-1.0 + 0j, -0.1 + 0.5j], [-1.1 + 0j, -0.2 + 0.4j], [-1.2 + 0j, -0.3 + 0.3j]])
    _, ax = plotting.new_figure()
    plotting.tracked_locus(ax, branches, [0.0, 1.0], branches[[0, 2]], label="k")
    branch_lines = [ln for ln in ax.lines if ln.get_color() == "0.45"]  # 3:1 on white
    assert len(branch_lines) == 2
    assert np.allclose(branch_lines[1].get_xdata(), branches[:, 1].real)
    start = [ln for ln in ax.lines if ln.get_marker() == "s"][0]
    assert np.allclose(start.get_xdata(), branches[0].real)


def test_level_boxes_and_marked_aircraft():
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 2)
    regions = {1: (0.35, 1.30, 0.16, 3.6), 2: (0.25, 2.00, 0.096, 10.0)}
    plotting.level_boxes(axs[1], regions, category="C")
    assert [p.get_label() for p in axs[1].patches] == ["Level 2, Category C", "Level 1, Category C"]
    plotting.level_boxes(axs[0], regions, category="C", dashed=True)
    assert [tuple(line.get_ydata()[:3]) for line in axs[0].lines] == [(0.16, 0.16, 3.6), (0.096, 0.096, 10.0)]
    plotting.mark_aircraft(axs, [("Boeing 747", "2", 0.62, 0.88, 0.15), ("Navion", "1", 0.70, 3.6, 2.9)])
    assert [t.get_text() for t in axs[1].texts] == ["B747 2", "Navion 1"]
    assert axs[1].lines[-1].get_marker() == "s" and axs[1].lines[-2].get_marker() == "o"
    plt.close(fig)


def test_published_modes_skip_what_a_table_does_not_give():
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 2)
    points = [("T9", "F-104 (SL)", 0.22, 2.8, None, None), ("T8", "v1", 0.3, 2.3, 0.07, 0.14)]
    plotting.published_modes(axs, points, {"T9": ("D", "C2"), "T8": ("^", "C1")}, annotate="T9")
    assert len(axs[0].lines) == 2 and len(axs[1].lines) == 1
    assert [t.get_text() for t in axs[0].texts] == ["F-104"] and not axs[1].texts
    plt.close(fig)


def test_computed_modes_and_damping_floors():
    """Circles for the 747, squares for another aircraft, no phugoid point without a zeta;
    one floor per level and category at the specification's own values."""
    from types import SimpleNamespace as Mode

    import matplotlib.pyplot as plt

    from smallpert.linear.flying_qualities import LEVELS, load_spec

    fig, axs = plt.subplots(1, 2)
    cases = [("Boeing 747", {"short_period": Mode(zeta=0.6, omega_n=0.9), "phugoid": Mode(zeta=0.04, omega_n=0.07)}),
             ("Navion", {"short_period": Mode(zeta=0.7, omega_n=3.6), "phugoid": Mode(zeta=None, omega_n=None)})]
    plotting.computed_modes(axs, cases)
    assert [(line.get_marker(), tuple(line.get_xdata())) for line in axs[0].lines] == [("o", (0.6,)), ("s", (0.7,))]
    assert [tuple(line.get_ydata()) for line in axs[1].lines] == [(0.07,)]
    spec = load_spec()
    plotting.damping_floors(axs, spec, LEVELS)
    floors = [line.get_xdata()[0] for line in axs[0].lines[2:]]
    assert floors == [spec.limit("short_period", lv, "III", cat).values["zeta_min"] for cat in "BC" for lv in LEVELS]
    assert axs[1].lines[-1].get_xdata()[0] == spec.limit("phugoid", 1, "III", "B").values["zeta_min"] == 0.04
    plt.close(fig)


def test_mode_roots_one_colour_per_case_one_label_each():
    from types import SimpleNamespace as Mode

    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 2)
    cases = [("a", [Mode(name="roll", eigenvalues=[-1.0]), Mode(name="dutch_roll", eigenvalues=[-0.1 + 1j, -0.1 - 1j]),
                    Mode(name="range", eigenvalues=[0.0])]),
             ("b", [Mode(name="dutch_roll", eigenvalues=[-0.2 + 2j, -0.2 - 2j])])]
    plotting.mode_roots(axs, cases, {"roll": "^", "dutch_roll": "o"}, label_mode="dutch_roll")
    for ax in axs:  # the range root has no marker: not drawn
        assert [(line.get_marker(), line.get_color()) for line in ax.lines] == [("^", "C0"), ("o", "C0"), ("o", "C1")]
        assert ax.get_legend_handles_labels()[1] == ["a", "b"]
        assert tuple(ax.lines[2].get_ydata()) == (2.0, -2.0)
    plt.close(fig)
