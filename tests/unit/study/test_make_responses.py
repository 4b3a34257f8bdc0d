"""study/make_responses.py, the generator of the reconstructed questionnaire export, still gives the shipped bytes."""

from doodlewalk.workflow.drawings import drawing_names
from support import REPO
from support.study_artifacts import study_generator

SHIPPED = sorted((REPO / "study" / "responses").glob("*.csv"))
DRAWINGS = drawing_names(REPO / "study" / "drawings")


def test_the_generator_reproduces_the_shipped_file():
    make_responses = study_generator("make_responses")
    rows = make_responses.make_responses(DRAWINGS[:38], seed=2020)
    assert make_responses.responses_csv(rows) == SHIPPED[0].read_bytes()
