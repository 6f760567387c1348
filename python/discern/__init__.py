"""discern from Python: the LP and MILP solvers, the data-driven abstraction and the model
discrimination of the discern C++ libraries, with numpy arrays in and out (docs/python.md).

    import discern
    r = discern.solve("afiro.mps.gz", verify=True)       # or a discern.Model
    r.status, r.objective, r.x, r.duals, r.verified

    m = discern.Model.from_arrays(c, A, row_lower, row_upper, col_lower, col_upper)
    a = discern.abstract(q, p, eps_p=0.01, pieces=4)      # a.eval(points), a.regions, a.save(path)
    models = discern.load_inclusion_models("scalar_pair.json")
    discern.detect(models, pair=(0, 1)).T                 # 4
    discern.invalidate(models, y).t_max
    discern.intent.run(regions=(2,))["table1"]

Bad input raises discern.InputError (a ValueError) with the message of the command line, naming
the file, the line and the field.
"""

from ._discern import (
    Abstraction,
    DetectResult,
    InclusionModel,
    InputError,
    InvalidationResult,
    IterationInfo,
    LpSolver,
    Model,
    SolveResult,
    abstract,
    detect,
    detect_all,
    inclusion_models_from_json,
    inclusion_models_to_json,
    invalidate,
    load_abstraction,
    load_inclusion_models,
    read_model,
    read_model_string,
    save_inclusion_models,
    solve,
)
from . import intent

# The classes of the compiled part show as discern.X (in reprs and tracebacks).
for _name in ("Abstraction", "DetectResult", "InclusionModel", "InputError", "InvalidationResult",
              "IterationInfo", "LpSolver", "Model", "SolveResult"):
    globals()[_name].__module__ = __name__
del _name

__all__ = [
    "Abstraction",
    "DetectResult",
    "InclusionModel",
    "InputError",
    "InvalidationResult",
    "IterationInfo",
    "LpSolver",
    "Model",
    "SolveResult",
    "abstract",
    "detect",
    "detect_all",
    "inclusion_models_from_json",
    "inclusion_models_to_json",
    "intent",
    "invalidate",
    "load_abstraction",
    "load_inclusion_models",
    "read_model",
    "read_model_string",
    "save_inclusion_models",
    "solve",
]

__version__ = "0.1.0"
