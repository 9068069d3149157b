"""An edited kernel never runs from the cache in its old form: numba's cache checks only the
file of the entry point it loads, so the model tag's type carries a digest of the solver's own
sources (`paper_solver.model_dispatch`)."""
from paper_solver import model_dispatch
from ocp.models import get_model


def test_the_tag_digest_covers_every_solver_source_file():
    names = {path.rsplit("/", 1)[-1] for path in model_dispatch._SOLVER_SOURCES}
    assert {"kernels.py", "fast_search.py", "line_search.py", "algorithm.py", "problem_data.py"} <= names


def test_editing_a_kernel_file_changes_the_tag_type(tmp_path, monkeypatch):
    model = get_model("single_integrator")
    before = model_dispatch._source_digest(model)
    edited = tmp_path / "kernels.py"
    edited.write_text(open([p for p in model_dispatch._SOLVER_SOURCES if p.endswith("/kernels.py")][0]).read() + "\n# edit\n")
    sources = tuple(str(edited) if p.endswith("/kernels.py") else p for p in model_dispatch._SOLVER_SOURCES)
    monkeypatch.setattr(model_dispatch, "_SOLVER_SOURCES", sources)
    assert model_dispatch._source_digest(model) != before
