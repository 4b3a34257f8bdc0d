"""The stage scripts' entry point: settings as command-line options (every field, its type and default, None as a number), an interrupt."""

import argparse
import dataclasses
import logging
import os
from types import SimpleNamespace

import pytest

from doodlewalk.workflow.cli import add_settings_options, settings_from_options, stage_entry


@dataclasses.dataclass
class Example:
    min_area: float = 0.5
    rounds: int = 3
    mode: str = "fast"
    seconds: float | None = None


def parse(argv):
    parser = argparse.ArgumentParser()
    add_settings_options(parser, Example)
    return settings_from_options(parser.parse_args(argv), Example)


def test_no_options_give_the_defaults():
    assert parse([]) == Example()


def test_options_are_typed_by_their_defaults_and_none_takes_a_number():
    assert parse(["--min-area", "2", "--rounds", "7", "--mode", "slow", "--seconds", "4.5"]) == \
        Example(min_area=2.0, rounds=7, mode="slow", seconds=4.5)
    assert isinstance(parse(["--min-area", "2"]).min_area, float)


def test_an_interrupted_stage_says_so_in_one_line_and_exits_130(capsys, caplog):
    def interrupted(argv):
        raise KeyboardInterrupt

    with caplog.at_level("WARNING"), pytest.raises(SystemExit) as exit_:
        stage_entry({"__name__": "__main__"}, lambda snakemake: None, interrupted)
    assert exit_.value.code == 130
    assert [r.getMessage() for r in caplog.records] == ["interrupted (Ctrl-C): run the same command again to go on"]
    assert "Traceback" not in capsys.readouterr().err


def test_an_interrupt_that_a_c_extension_turned_into_its_own_error_still_ends_quietly(capsys, caplog):
    """Regression: Ctrl-C landing inside pybox2d's SWIG conversion of a vector (body.massData) came
    out as "TypeError: Expected tuple or list of length 2, got length -1", with a traceback."""
    import signal

    def swig_like(argv):
        try:
            os.kill(os.getpid(), signal.SIGINT)
            for _ in range(1000):  # the handler runs at the next bytecode boundary
                pass
        except KeyboardInterrupt:
            raise TypeError("Expected tuple or list of length 2, got length -1") from None

    previous = signal.getsignal(signal.SIGINT)
    try:
        with caplog.at_level("WARNING"), pytest.raises(SystemExit) as exit_:
            stage_entry({"__name__": "__main__"}, lambda snakemake: None, swig_like)
    finally:
        signal.signal(signal.SIGINT, previous)
    assert exit_.value.code == 130
    assert [r.getMessage() for r in caplog.records] == ["interrupted (Ctrl-C): run the same command again to go on"]
    assert "Traceback" not in capsys.readouterr().err


def test_an_error_without_an_interrupt_is_still_raised():
    import signal

    def broken(argv):
        raise TypeError("a real bug")

    previous = signal.getsignal(signal.SIGINT)
    try:
        with pytest.raises(TypeError, match="a real bug"):
            stage_entry({"__name__": "__main__"}, lambda snakemake: None, broken)
    finally:
        signal.signal(signal.SIGINT, previous)


def test_a_snakemake_job_holds_opencv_to_its_declared_threads(tmp_path, monkeypatch):
    # OpenCV's pool ignores OMP_NUM_THREADS, so a `threads: 1` job ran one thread per core.
    import cv2

    # setenv records the variable's first state, so the value the stage entry sets is undone too
    # (delenv of an absent variable records nothing, and the 1 leaked into later tests' subprocesses).
    monkeypatch.setenv("OPENCV_FOR_THREADS_NUM", "2")
    job = SimpleNamespace(log=[str(tmp_path / "job.log")], threads=1)
    before, root = cv2.getNumThreads(), logging.getLogger()
    handlers, level = root.handlers[:], root.level
    seen = []
    try:
        cv2.setNumThreads(2)
        stage_entry({"snakemake": job}, lambda snakemake: seen.append(cv2.getNumThreads()), lambda argv: 0)
        assert seen == [1]
        assert os.environ["OPENCV_FOR_THREADS_NUM"] == "1"  # for a pool a lazy import makes later
    finally:
        cv2.setNumThreads(before)
        for handler in root.handlers[:]:
            root.removeHandler(handler)
            handler.close()
        root.handlers[:], root.level = handlers, level
