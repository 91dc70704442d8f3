"""The stick-figure drawing: what it draws and where."""

import warnings

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import mvma2d  # noqa: E402
from mvma2d.plot.stick import draw_frame, frame_sequence  # noqa: E402
from tests.conftest import DECKS  # noqa: E402


@pytest.fixture(scope="module")
def example_1():
    warnings.simplefilter("ignore", mvma2d.DeckWarning)
    deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    deck.controls.end_time = 20.0
    return mvma2d.simulate(deck)


def test_frame_draws_links_ellipses_and_segments_in_vehicle_inches(example_1):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    draw_frame(ax, example_1, 0.0)
    deck = example_1.deck
    n_segments = sum(len(r.segments) for r in deck.regions.values())
    assert len(ax.patches) == len(deck.ellipses)
    assert len(ax.lines) == 10 + 1 + n_segments    # link lines, centres of mass, segments
    # the hip joint is drawn where category 13 puts it
    hip = example_1.table(13).iloc[0]
    drawn = np.vstack([line.get_xydata() for line in ax.lines[:10]])
    assert np.min(np.hypot(drawn[:, 0] - hip["hip x [in]"], drawn[:, 1] - hip["hip z [in]"])) < 1e-9
    assert ax.yaxis_inverted()   # z down
    plt.close(fig)


def test_sequence_has_one_panel_per_time(example_1):
    fig = frame_sequence(example_1, [0, 10, 20])
    assert sum(ax.get_visible() for ax in fig.axes) == 3
    assert [ax.get_title() for ax in fig.axes] == ["0 ms", "10 ms", "20 ms"]


def test_contact_arrows_point_along_the_recorded_forces(example_1):
    """One arrow per loaded contact at 20 ms, from the contact point, along the force in vehicle axes."""
    import matplotlib.pyplot as plt

    from mvma2d.plot.stick import _Frames

    f = _Frames(example_1)
    row = f.row(20.0)
    arrows = f.arrows(row)
    t4 = example_1.table(4)
    loaded = t4[(t4["time [ms]"] == 20.0) & (t4["normal force [lb]"] > 0)]
    assert len(arrows) == len(loaded) > 0
    # each arrow starts at a contact point category 4 prints, with its normal and friction force
    printed = sorted(zip(loaded["contact vehicle x [in]"], loaded["contact vehicle z [in]"],
                         np.hypot(loaded["normal force [lb]"], loaded["tangential force [lb]"])))
    drawn = sorted((p[0], p[1], float(np.hypot(*f))) for p, f in arrows)
    np.testing.assert_allclose(drawn, printed, rtol=1e-9, atol=1e-9)
    fig, ax = plt.subplots()
    draw_frame(ax, example_1, 20.0, force_scale=0.05)
    assert len(ax.texts) == len(arrows)                 # annotations carry the arrows
    start = np.array(ax.texts[0].xyann)
    tip = np.array(ax.texts[0].xy)
    np.testing.assert_allclose(tip - start, arrows[0][1] * 0.05)
    plt.close(fig)


def test_animation_has_a_frame_per_output_time_and_writes_html_and_gif(example_1, tmp_path):
    from mvma2d.plot.stick import animate, animation_html, save_gif

    anim = animate(example_1)
    assert len(list(anim.new_frame_seq())) == len(example_1.time)
    assert "<script" in anim.to_jshtml()
    html = animation_html(example_1, [0, 10, 20])
    assert html.count("data:image/png;base64") == 3
    path = save_gif(example_1, tmp_path / "run.gif", [0, 10, 20], fps=5)
    from PIL import Image

    with Image.open(path) as gif:
        assert gif.n_frames == 3


def test_belts_are_drawn_from_their_anchors_to_their_attachments():
    """Example 2 at time zero: the upper harness from anchor A3 (0, -33.52) to the attachment the
    printed heading -26.485 deg confirms (13.4645, -26.8113 in, SPEC BLT-G2), in the stick
    figure (green) and the printer plot ('=')."""
    import matplotlib.pyplot as plt

    from mvma2d.plot.printer_plot import deck_geometry, printer_plot_deck

    deck = mvma2d.load_deck(DECKS / "tutorial_example_2.dat")
    geo = deck_geometry(deck)
    belts = dict(geo.belts)
    assert list(belts) == ["lap belt", "upper torso belt", "lower torso belt"]
    np.testing.assert_allclose(belts["upper torso belt"], [[0.0, -33.52], [13.4645, -26.8113]], atol=1e-4)
    assert belts["lap belt"].shape == (3, 2)      # A1, the lower torso point, A2
    fig, ax = plt.subplots()
    mvma2d.plot.stick.draw_posture(ax, geo)
    green = [line for line in ax.lines if line.get_color() == "tab:green"]
    assert len(green) == 3
    np.testing.assert_allclose(np.column_stack(green[1].get_data()), belts["upper torso belt"])
    plt.close(fig)
    assert printer_plot_deck(deck).count("=") > 20
