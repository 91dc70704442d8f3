"""The editors' callbacks, driven directly and through their controls, as a notebook would."""

import copy
import time
import warnings

import numpy as np
import pytest

import mvma2d
from mvma2d.io.text import write_toml
from mvma2d.positioning import get_coordinate
from mvma2d.widgets import EllipseEditor, PostureEditor, RegionEditor
from tests.conftest import DECKS


@pytest.fixture(scope="module")
def deck():
    warnings.simplefilter("ignore", mvma2d.DeckWarning)
    return mvma2d.load_deck(DECKS / "tutorial_example_1.dat")


def same_except(a, b, change):
    """The TOML texts of two decks are equal once ``change`` is applied to a copy of ``a``."""
    expected = copy.deepcopy(a)
    change(expected)
    return write_toml(expected) == write_toml(b)


def test_posture_slider_redraws_with_new_residuals(deck):
    editor = PostureEditor(deck)
    image, before = editor.image.value, editor.residuals
    assert before.upward_force == pytest.approx(208.5, abs=0.1)
    editor.sliders["Z2"].value = deck.initial.z2 - 0.3        # what a slider drag does
    assert editor.deck.initial.z2 == pytest.approx(deck.initial.z2 - 0.3)
    assert editor.residuals.upward_force < before.upward_force    # lifted off the cushion a little
    assert editor.image.value != image and editor.image.value[:4] == b"\x89PNG"
    assert "upward force" in editor.status.value
    assert editor.last_update_seconds > 0 and editor.redraw_seconds > 0
    assert deck.initial.z2 == -21.4                               # the caller's deck is untouched


def test_posture_solve_then_save_keeps_every_other_field(deck, tmp_path):
    editor = PostureEditor(deck)
    found = editor.solve()
    assert abs(found.after.largest_angular_acceleration[1]) < abs(found.before.largest_angular_acceleration[1]) / 10
    for name, slider in editor.sliders.items():
        assert slider.value == pytest.approx(get_coordinate(editor.deck, name))
    path = tmp_path / "seated.toml"
    assert editor.save(path) == path
    again = mvma2d.load_deck(path)

    def solved(d):
        d.initial = copy.deepcopy(found.deck.initial)
    assert same_except(deck, again, solved)
    assert editor.save(path) is None and "exists" in editor.status.value       # never replaced unasked
    assert editor.save(path, overwrite=True) == path


def test_ellipse_editor_moves_resizes_adds_and_removes(deck, tmp_path):
    editor = EllipseEditor(deck)
    editor.names.value = "KNEE"
    editor.numbers["semi_axis_along"].value = 3.0                # through the control
    assert editor.deck.ellipses["KNEE"].semi_axis_along == 3.0
    editor.set_field("material", "CHESTMATL")
    assert editor.deck.ellipses["KNEE"].material == "CHESTMATL"
    editor.set_field("material", "(rigid)")
    assert editor.deck.ellipses["KNEE"].material == ""
    editor.add("chin", link=1, x=-2.0, z=0.0)
    assert "CHIN" in editor.deck.ellipses and editor.selected == "CHIN"
    naming = {(i.first, i.second) for i in deck.interactions if "KNEE" in (i.first, i.second)}
    dropped = editor.remove("KNEE")
    assert naming and {(i.first, i.second) for i in dropped} == naming
    assert all("KNEE" not in (i.first, i.second) for i in editor.deck.interactions)
    assert "KNEE" in deck.ellipses                                # the caller's deck keeps it
    with pytest.raises(KeyError, match="no field 'radius'"):
        editor.set_field("radius", 1.0)


def test_ellipse_editor_reports_a_bad_value_and_will_not_save_it(deck, tmp_path):
    editor = EllipseEditor(deck)
    editor.select("HEAD")
    editor.set_field("friction_class", 9)                         # classes are 1-5 (card 219)
    assert "color:#b00020" in editor.status.value
    assert editor.save(tmp_path / "bad.dat") is None and not (tmp_path / "bad.dat").exists()


def test_region_editor_moves_an_intruding_segment_with_its_motion(deck):
    editor = RegionEditor(deck)
    editor.select("INSTRUMENT PANEL", 0)
    seg = editor.deck.regions["INSTRUMENT PANEL"].segments[0]
    before = [(p.xa, p.za, p.xb, p.zb) for p in seg.motion]
    editor.set_endpoint("A", before[0][0] + 1.0, before[0][1] - 0.5)
    after = [(p.xa, p.za, p.xb, p.zb) for p in seg.motion]
    np.testing.assert_allclose(np.array(after) - np.array(before), [[1.0, -0.5, 0.0, 0.0]] * len(before))
    assert editor.ends["xa"].value == pytest.approx(before[0][0] + 1.0)


def test_region_editor_drags_the_nearest_endpoint_by_the_dragged_amount(deck):
    editor = RegionEditor(deck)
    bar = deck.regions["KNEE BAR"].segments[0].motion[0]
    picked = editor.press(bar.xb + 0.2, bar.zb - 0.1)
    assert picked == ("KNEE BAR", 0, "B") and editor.current == ("KNEE BAR", 0)
    editor.drag(bar.xb + 2.2, bar.zb - 0.6)       # the pointer moves 2 in along x, 0.5 in up
    editor.release()
    moved = editor.deck.regions["KNEE BAR"].segments[0].motion[0]
    assert (moved.xb, moved.zb) == pytest.approx((bar.xb + 2.0, bar.zb - 0.5))
    assert editor.press(-100.0, -100.0) is None


def test_region_editor_hatches_the_side_the_direction_factor_gives(deck):
    editor = RegionEditor(deck)
    editor.select("KNEE BAR")
    names = list(deck.regions)
    index = sum(len(deck.regions[n].segments) for n in names[:names.index("KNEE BAR")])
    side = editor._sides[index]
    editor.direction.value = -1                                   # through the control
    assert editor.deck.regions["KNEE BAR"].segments[0].direction_factor == -1
    assert editor._sides[index] == -side
    editor.set_region_field("material", "(rigid)")
    assert editor.deck.regions["KNEE BAR"].material == ""


def test_region_editor_reads_segments_as_text(deck):
    editor = RegionEditor(deck)
    editor.select("SEAT CUSHION")
    text = editor.text.value
    assert text.splitlines()[1].startswith('"CUSHION LINE 1"')
    lines = text.splitlines()
    words = lines[2].split('" ')[1].split()
    words[0] = str(float(words[0]) + 1.0)                         # move CUSHION LINE 2's A forward 1 in
    lines[2] = '"CUSHION LINE 2" ' + " ".join(words)
    assert editor.apply_text("\n".join(lines))
    moved = editor.deck.regions["SEAT CUSHION"].segments[1].motion[0].xa
    assert moved == pytest.approx(deck.regions["SEAT CUSHION"].segments[1].motion[0].xa + 1.0)
    before = copy.deepcopy(editor.deck)
    assert not editor.apply_text(text.replace("CUSHION LINE 2\" ", "CUSHION LINE 2\" x", 1))
    assert "line 2, xa: not a number" in editor.status.value
    assert not editor.apply_text(text.splitlines()[1])            # one line for two segments
    assert write_toml(editor.deck) == write_toml(before)          # a bad text changes nothing


def test_region_editor_follows_mouse_events_on_a_canvas(deck):
    """connect(): press, motion and release events on the figure's canvas drag an endpoint, as
    ipympl delivers them (here synthesised on the Agg canvas, in pixels)."""
    from matplotlib.backend_bases import MouseEvent

    editor = RegionEditor(deck)
    canvas = editor.figure.canvas
    editor.connect(canvas)
    bar = copy.deepcopy(editor.deck.regions["KNEE BAR"].segments[0].motion[0])

    def send(name, x, z, button=1):
        px, py = editor.ax.transData.transform((x, z))
        canvas.callbacks.process(name, MouseEvent(name, canvas, px, py, button=button))

    send("button_press_event", bar.xa, bar.za)
    send("motion_notify_event", bar.xa - 1.5, bar.za + 0.5)
    send("button_release_event", bar.xa - 1.5, bar.za + 0.5)
    moved = editor.deck.regions["KNEE BAR"].segments[0].motion[0]
    assert (moved.xa, moved.za) == pytest.approx((bar.xa - 1.5, bar.za + 0.5), abs=1e-6)
    send("motion_notify_event", bar.xa, bar.za)                   # released: no more dragging
    assert moved.xa == pytest.approx(bar.xa - 1.5, abs=1e-6)


def test_ellipse_editor_saves_every_field_it_does_not_show(deck, tmp_path):
    editor = EllipseEditor(deck)
    editor.select("THIGH")
    editor.set_field("semi_axis_across", 3.5)
    again = mvma2d.load_deck(editor.save(tmp_path / "thigh.toml"))

    def wider(d):
        d.ellipses["THIGH"].semi_axis_across = 3.5
    assert same_except(deck, again, wider)


def test_explore_shows_the_numbers_a_callback_returns_beside_its_baseline():
    """A "Try it" cell: the callback stays a plain function; the widget displays its numbers, and
    after a control moves, the numbers at the starting values beside them."""
    import ipywidgets

    from mvma2d.widgets.explore import explore, numbers_table

    calls = []

    def show(r_ratio=0.5, steps=2):
        calls.append((r_ratio, steps))
        return {"rebound [deg/s]": 10.0 * r_ratio, "steps": steps}

    w = explore(show, r_ratio=ipywidgets.FloatSlider(value=0.5, min=0.0, max=1.0, step=0.1), steps=(1, 5))
    assert w.auto_display
    assert calls == [(0.5, 2)]
    assert w.result.loc["rebound [deg/s]", "value"] == 5.0
    assert w.result.loc["steps", "value"] == 2 and isinstance(w.result.loc["steps", "value"], int)
    w.children[0].value = 0.8
    assert calls[-1] == (0.8, 2)
    assert w.result.loc["rebound [deg/s]"].tolist() == [8.0, 5.0]
    assert list(w.result.columns) == ["value", "baseline"]
    with pytest.raises(TypeError, match="mapping"):
        numbers_table(3.0)


def test_explore_fails_where_it_is_built_if_its_first_call_fails():
    """ipywidgets only logs a callback's error; a notebook cell whose "Try it" cannot draw must fail."""
    import ipywidgets

    from mvma2d.widgets.explore import explore

    def show(x=1.0):
        return 1.0 / (x - 1.0)

    with pytest.raises(ZeroDivisionError):
        explore(show, x=ipywidgets.FloatSlider(value=1.0, min=0.0, max=2.0))


def test_posture_sliders_span_a_fine_range_around_the_loaded_posture(deck):
    """Issue 17: +-30 deg and +-3 in around the loaded value in steps of 0.1 deg and 0.01 in, units in
    the labels; the range control widens them, centred on the values now."""
    editor = PostureEditor(deck)
    lower = editor.sliders["lower_torso"]
    assert (lower.min, lower.value, lower.max, lower.step) == pytest.approx((119.5, 149.5, 179.5, 0.1))
    z2 = editor.sliders["Z2"]
    assert (z2.min, z2.max, z2.step) == pytest.approx((-24.4, -18.4, 0.01))
    assert lower.description == "lower_torso [deg]" and z2.description == "Z2 [in]"
    editor.set_coordinate("lower_torso", 140.0)
    editor.range.value = "wide"
    assert (lower.min, lower.value, lower.max) == pytest.approx((50.0, 140.0, 230.0))
    assert editor.deck.initial.angles[3] == 140.0


def test_set_coordinate_moves_its_slider(deck):
    """set_coordinate("lower_torso", 148) left the slider at 149.5 while the deck used 148."""
    editor = PostureEditor(deck)
    editor.set_coordinate("lower_torso", 148.0)
    assert editor.sliders["lower_torso"].value == 148.0
    assert editor.deck.initial.angles[3] == 148.0
    editor.set_coordinate("Z2", -30.0)                 # beyond the slider's range: it widens
    assert editor.sliders["Z2"].value == -30.0 and editor.sliders["Z2"].min <= -30.0


def test_a_drag_never_queues_more_updates_than_the_kernel_can_make(deck):
    """While values come faster than an update takes, the editor keeps the latest and applies it once
    the last update's time has passed; the drag's final value always lands."""
    import asyncio

    editor = PostureEditor(deck)
    updates = []
    original = editor.update
    editor.update = lambda: updates.append(editor.deck.initial.angles[3]) or original()

    async def drag():
        editor.last_update_seconds = 0.2            # as if each update took 200 ms
        editor._last_done = time.perf_counter()
        for value in (149.0, 148.5, 148.0, 147.5):   # a drag, faster than that
            editor.sliders["lower_torso"].value = value
        assert updates == []                          # none applied yet: one pending
        await asyncio.sleep(0.3)

    asyncio.run(drag())
    assert updates == [147.5]
    assert editor.deck.initial.angles[3] == 147.5
    editor.sliders["lower_torso"].value = 147.0       # no event loop (a script, a test): at once
    assert updates == [147.5, 147.0]


def test_residuals_are_coloured_against_their_goal():
    from mvma2d.widgets.posture import COLOURS, goal_colour

    assert goal_colour(0.05, "g") == COLOURS[0]
    assert goal_colour(-0.5, "g") == COLOURS[1]
    assert goal_colour(1.71, "g") == COLOURS[2]
    assert goal_colour(0.275, "ratio") == COLOURS[1]      # Example 1's +27.5 % of its weight
    assert goal_colour(500.0, "in-lb") == ""


def test_a_background_solve_keeps_the_interface_and_shows_its_progress(deck):
    editor = PostureEditor(deck)
    thread = editor.solve(background=True)
    thread.join(timeout=120)
    assert not thread.is_alive()
    assert "evaluations, cost" in editor.progress.value
    assert "solved" in editor.status.value
    assert editor.before is not None                   # the start posture, drawn dashed
    for name, slider in editor.sliders.items():
        assert slider.value == pytest.approx(get_coordinate(editor.deck, name)) and not slider.disabled
    assert editor.cancel_button.disabled and not editor.solve_button.disabled
    editor.set_coordinate("Z2", editor.deck.initial.z2 - 0.1)
    assert editor.before is None                       # a change of hand ends the comparison


def test_a_cancelled_solve_leaves_the_posture_as_it_was(deck):
    editor = PostureEditor(deck)
    before = copy.deepcopy(editor.deck.initial)
    original = editor._report
    editor._report = lambda n, cost: (editor.cancel(), original(n, cost))[1]   # cancel pressed at once
    assert editor.solve(settle_time=0.0) is None
    assert "cancelled after 1 evaluations" in editor.status.value
    assert editor.deck.initial == before and editor.before is None


def test_solve_equilibrium_stops_when_its_progress_asks():
    from mvma2d.positioning import SolveCancelled, solve_equilibrium

    deck = mvma2d.load_deck(DECKS / "tutorial_example_1.dat")
    seen = []
    with pytest.raises(SolveCancelled) as stopped:
        solve_equilibrium(deck, progress=lambda n, cost: seen.append((n, cost)) or n >= 3)
    assert stopped.value.evaluations == 3 and [n for n, _ in seen] == [1, 2, 3]
    assert all(cost > 0 for _, cost in seen)


def test_the_front_ends_snapped_echo_of_a_solved_posture_changes_nothing(deck):
    """Found in Voila: the browser snaps a solved value (off the 0.1 deg grid) to the slider's step
    and sends it back; that echo must neither move the posture nor end the before/after view."""
    editor = PostureEditor(deck)
    editor.solve(settle_time=0.0)
    solved = copy.deepcopy(editor.deck.initial)
    slider = editor.sliders["lower_torso"]
    snapped = round(slider.value / slider.step) * slider.step
    assert snapped != solved.angles[3]                                  # the echo differs from the deck
    slider.value = snapped                                              # what the front end sends back
    assert editor.deck.initial == solved and editor.before is not None
    slider.value = slider.value + slider.step                           # one step of a real drag
    assert editor.deck.initial.angles[3] == pytest.approx(slider.value) and editor.before is None


def test_a_dragged_endpoint_is_a_plain_float_in_the_text_and_the_status(deck):
    """Issue 17: through ipympl the deck changed but the text area kept the old endpoints, so apply
    text undid the drag; numpy floats reached the deck; the status was a dataclass repr."""
    import numpy as np

    editor = RegionEditor(deck)
    editor.select("KNEE BAR")
    pick = editor.press(36.62, -20.38)
    assert pick == ("KNEE BAR", 0, "A")
    editor.drag(np.float64(37.5), np.float64(-21.0))       # what a canvas event carries
    editor.release()
    p = editor.deck.regions["KNEE BAR"].segments[0].motion[0]
    assert (p.xa, p.za) == (37.5, -21.0) and type(p.xa) is float and type(p.za) is float
    assert '"KNEE BAR" 37.5 -21 ' in editor.text.value
    assert editor.apply_text(editor.text.value)              # applying the text keeps the drag
    assert (p.xa, p.za) == (37.5, -21.0)
    assert "KNEE BAR segment 0 'KNEE BAR': A (37.5, -21) in" in editor.status.value
    assert "np.float64" not in editor.status.value and "Segment(" not in editor.status.value


def test_an_editor_draws_into_the_canvas_it_is_given(deck):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    editor = RegionEditor(deck)
    image = editor.image.value
    canvas = FigureCanvasAgg(Figure())
    drawn = []
    canvas.draw_idle = lambda: drawn.append(True)
    editor.connect(canvas)
    assert editor.figure is canvas.figure and editor.ax.lines and drawn
    editor.select("KNEE BAR")
    editor.set_endpoint("A", 37.0, -20.0)
    assert len(drawn) >= 2 and editor.image.value == image      # the canvas follows, not the PNG


def test_form_labels_carry_their_units_and_fit(deck):
    regions, ellipses = RegionEditor(deck), EllipseEditor(deck)
    assert regions.numbers["penetration_limit"].description == "penetration limit [in]"
    assert regions.ends["xa"].description == "xa [in]"
    assert ellipses.numbers["semi_axis_along"].description == "semi axis along [in]"
    assert regions.numbers["penetration_limit"].style.description_width == "11em"
    ellipses.select("HIP")
    assert ellipses.describe().startswith("HIP on the lower torso: centre (-0.12, 0) in")


def test_the_workbench_edits_one_deck_across_its_editors_and_saves_it_once(deck, tmp_path):
    """A solved posture and a moved knee bar were two files to merge by hand; now one deck."""
    from mvma2d.widgets import Workbench

    bench = Workbench(deck)
    assert not bench.dirty and "no unsaved" in bench.marker.value
    bench.posture.set_coordinate("lower_torso", 148.0)
    bench.regions.select("KNEE BAR")
    bench.regions.set_endpoint("A", 37.0, -20.0)
    assert bench.deck.initial.angles[3] == 148.0
    assert bench.deck.regions["KNEE BAR"].segments[0].motion[0].xa == 37.0
    assert bench.posture.deck is bench.deck is bench.regions.deck is bench.ellipses.deck
    assert bench.dirty and "unsaved changes" in bench.marker.value
    # the posture editor now evaluates the moved knee bar: its model was rebuilt
    assert bench.posture.evaluate.deck.regions["KNEE BAR"].segments[0].motion[0].xa == 37.0
    path = tmp_path / "both.toml"
    assert bench.save(path) == path and not bench.dirty
    again = mvma2d.load_deck(path)
    assert again.initial.angles[3] == 148.0 and again.regions["KNEE BAR"].segments[0].motion[0].xa == 37.0
    assert deck.initial.angles[3] == 149.5            # the caller's deck is untouched



def test_a_solved_posture_and_a_moved_knee_bar_are_one_deck_mvma2d_check_accepts(deck, tmp_path, capsys):
    """Issue 17's criterion: one file, with the same warnings as the loaded deck and no error."""
    from mvma2d.cli import main
    from mvma2d.widgets import Workbench

    bench = Workbench(deck, interactive=False)
    found = bench.posture.solve()
    bench.regions.select("KNEE BAR")
    bench.regions.set_endpoint("A", 37.0, -20.0)
    path = tmp_path / "positioned.dat"
    assert bench.save(path) == path
    back = mvma2d.load_deck(path)
    assert back.initial.angles == pytest.approx(found.deck.initial.angles, abs=0.01)   # card precision
    assert back.regions["KNEE BAR"].segments[0].motion[0].xa == 37.0
    assert main(["check", str(DECKS / "tutorial_example_1.dat")]) == 0
    loaded = capsys.readouterr().out.splitlines()[-1]
    assert main(["check", str(path)]) == 0
    checked = capsys.readouterr().out.splitlines()[-1]
    assert checked.split(": ", 1)[1] == loaded.split(": ", 1)[1] == "0 errors, 3 warnings"

def test_undo_redo_and_reset_walk_the_history_and_every_editor_follows(deck):
    from mvma2d.widgets import Workbench

    bench = Workbench(deck)
    assert bench.undo_button.disabled and bench.redo_button.disabled
    bench.posture.set_coordinate("lower_torso", 148.0)
    bench.ellipses.select("HIP")
    bench.ellipses.set_field("semi_axis_along", 5.0)
    assert bench.position == 2
    assert bench.undo()                                   # the ellipse again
    assert bench.deck.ellipses["HIP"].semi_axis_along == 4.5
    assert bench.ellipses.numbers["semi_axis_along"].value == 4.5
    assert bench.undo()                                   # the posture again
    assert bench.deck.initial.angles[3] == 149.5 and bench.posture.sliders["lower_torso"].value == 149.5
    assert not bench.undo() and not bench.dirty
    assert bench.redo() and bench.posture.sliders["lower_torso"].value == 148.0
    bench.posture.set_coordinate("Z2", -21.0)             # a new edit drops what could be redone
    assert bench.redo_button.disabled
    bench.reset()
    assert bench.deck == deck and not bench.dirty
    assert bench.undo() and bench.deck.initial.z2 == -21.0     # reset is a step too


def test_saving_over_a_file_asks_in_the_interface(deck, tmp_path):
    from mvma2d.widgets import Workbench

    path = tmp_path / "seated.toml"
    path.write_text("what the user wrote\n")
    bench = Workbench(deck)
    bench.posture.set_coordinate("lower_torso", 148.0)
    bench.path.value = str(path)
    bench.save_button.click()
    assert path.read_text() == "what the user wrote\n"     # nothing replaced unasked
    assert bench.confirm.layout.display == "flex" and "replace it?" in bench.confirm_text.value
    bench.keep_button.click()
    assert bench.confirm.layout.display == "none" and path.read_text() == "what the user wrote\n"
    bench.save_button.click()
    bench.replace_button.click()
    assert mvma2d.load_deck(path).initial.angles[3] == 148.0 and not bench.dirty
    assert bench.confirm.layout.display == "none" and "saved" in bench.status.value


def test_an_ellipse_dragged_on_the_canvas_follows_the_mouse_on_its_link(deck):
    """The centre is affine in the ellipse's link coordinates; a drag of (1, -0.5) in the vehicle
    frame moves the drawn centre by exactly that, whatever the link's angle and axis sign."""
    from mvma2d.plot.printer_plot import deck_geometry

    editor = EllipseEditor(deck)
    names = list(editor.deck.ellipses)
    before = deck_geometry(editor.deck).ellipses[names.index("HIP")][0]
    assert editor.press(before[0] + 0.3, before[1]) == "HIP"
    editor.drag(before[0] + 1.3, before[1] - 0.5)
    editor.release()
    after = deck_geometry(editor.deck).ellipses[names.index("HIP")][0]
    np.testing.assert_allclose(after - before, [1.0, -0.5], atol=1e-9)
    e = editor.deck.ellipses["HIP"]
    assert type(e.x) is float and editor.numbers["x"].value == e.x
    assert editor.key("right")                           # the arrow keys nudge by 0.1 in
    np.testing.assert_allclose(deck_geometry(editor.deck).ellipses[names.index("HIP")][0] - after, [0.1, 0.0],
                               atol=1e-9)
    assert not editor.key("a")


def test_arrow_keys_nudge_the_endpoint_last_picked(deck):
    editor = RegionEditor(deck)
    editor.press(39.29, -12.84)                          # KNEE BAR end B
    editor.release()
    assert editor.key("shift+up")                        # ten steps up the screen: -1 in of z
    p = editor.deck.regions["KNEE BAR"].segments[0].motion[0]
    assert (p.xb, p.zb) == pytest.approx((39.29, -13.84)) and (p.xa, p.za) == (36.62, -20.38)


def test_the_workbench_draws_on_ipympl_canvases_when_it_can(deck):
    pytest.importorskip("ipympl")
    from ipympl.backend_nbagg import Canvas

    from mvma2d.widgets import Workbench

    bench = Workbench(deck)
    assert bench.interactive
    for editor in bench.editors:
        assert isinstance(editor.view.children[0], Canvas) and editor.figure is editor.canvas.figure
    still = Workbench(deck, interactive=False)
    assert not still.interactive and still.regions.view.children[0] is still.regions.image


def test_the_canvas_mouse_drags_an_endpoint(deck):
    """The mouse events an interactive canvas delivers reach press, drag and release."""
    from matplotlib.backend_bases import MouseEvent
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    editor = RegionEditor(deck)
    canvas = FigureCanvasAgg(Figure(figsize=(6.5, 4.5)))
    editor.connect(canvas)
    editor.select("KNEE BAR")
    a = editor.ax.transData.transform((36.62, -20.38))
    b = editor.ax.transData.transform((38.62, -20.38))
    MouseEvent("button_press_event", canvas, *a, button=1)._process()
    MouseEvent("motion_notify_event", canvas, *b, button=1)._process()
    MouseEvent("button_release_event", canvas, *b, button=1)._process()
    p = editor.deck.regions["KNEE BAR"].segments[0].motion[0]
    assert (p.xa, p.za) == pytest.approx((38.62, -20.38)) and editor._dragging is None


def test_a_mouse_drag_is_one_step_of_the_workbench_history(deck):
    """Found in Voila: every motion event was a step, so undo went back one event of the drag."""
    from mvma2d.widgets import Workbench

    bench = Workbench(deck, interactive=False)
    regions = bench.regions
    regions.press(36.62, -20.38)
    for x in (37.0, 37.5, 38.0, 38.5):
        regions.drag(x, -20.38)
    assert bench.position == 0                      # nothing recorded mid-drag
    regions.release()
    assert bench.position == 1
    assert bench.posture.evaluate.deck.regions["KNEE BAR"].segments[0].motion[0].xa == 38.5
    bench.undo()
    assert bench.deck.regions["KNEE BAR"].segments[0].motion[0].xa == 36.62


def test_a_hidden_tab_draws_what_changed_only_when_it_is_shown(deck):
    """Found in Voila: a posture drag redrew the ellipse and region figures on their hidden tabs too,
    tripling the time to the painted posture figure."""
    from mvma2d.widgets import Workbench

    bench = Workbench(deck, interactive=False)
    shown = bench.regions.image.value
    bench.posture.set_coordinate("lower_torso", 140.0)
    assert bench.regions.image.value == shown and bench.regions._stale
    bench.tabs.selected_index = 2
    assert bench.regions.image.value != shown and not bench.regions._stale
    assert bench.posture.hidden and bench.ellipses.hidden


def test_a_canvas_redraws_only_the_drawing_while_the_axes_stay_as_they_were(deck):
    """Blitting: the axes of the last full draw are reused while the view holds; the image is the
    one a full draw makes, but for where the drawing crosses the frame (drawn over it, not under)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    editor = PostureEditor(deck)
    canvas = FigureCanvasAgg(Figure(figsize=(6.0, 4.5)))
    full_draws = []
    canvas.mpl_connect("draw_event", lambda e: full_draws.append(1))
    editor.use_canvas(canvas)
    canvas.draw()
    drawn = len(full_draws)
    limits = editor.ax.get_xlim(), editor.ax.get_ylim()
    editor.set_coordinate("lower_torso", get_coordinate(editor.deck, "lower_torso") + 1.0)
    assert (editor.ax.get_xlim(), editor.ax.get_ylim()) == limits      # the view held
    assert len(full_draws) == drawn                                    # and was not drawn anew
    blitted = np.asarray(canvas.buffer_rgba()).copy()
    canvas.draw()
    full = np.asarray(canvas.buffer_rgba())
    assert blitted.shape == full.shape
    differ = np.any(blitted != full, axis=2).mean()
    assert 0 <= differ < 0.005, f"{differ:.2%} of the pixels differ from a full draw"
    editor.set_coordinate("lower_torso", get_coordinate(editor.deck, "lower_torso") - 60.0)
    assert len(full_draws) == drawn + 2, "a posture that leaves the view draws the axes anew"


def test_the_view_holds_while_the_drawing_stays_well_inside_it(deck):
    editor = PostureEditor(deck)
    points = np.array([[0.0, 0.0], [10.0, 20.0]])
    first = editor.frame(points)
    assert editor.frame(points + 0.3) == first                  # a small move: the same frame
    assert editor.frame(points * 0.5) != first                  # shrunk well inside: refitted
    assert editor.frame(points + 5.0) != first                  # out of it: refitted
