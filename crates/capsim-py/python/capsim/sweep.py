"""Steady states over a grid of problems, one task per point, on a dask.distributed cluster
(or in this process), with results gathered into one table and a store that makes a rerun
compute only the missing points: free capsules and drops (``capsim.Problem``) or capsules in
a tube (``capsim.tube``)."""

import hashlib
import itertools
import json
import os
import time
from pathlib import Path

from ._capsim import Problem, check_tube_keys, tube

COLUMNS = ["status", "reason", "deformation", "taylor_deformation", "max_stretch",
           "equator_tension", "unstable_modes", "wall_seconds", "resumed"]
TUBE_COLUMNS = ["status", "reason", "velocity", "extra_pressure_drop",
                "extra_pressure_drop_reciprocal", "length", "width", "gap", "compression",
                "wall_seconds", "resumed"]
MODELS = ("free", "tube")


def _points(grid):
    """The grid as a list of keyword dicts: a dict of lists (their Cartesian product) or an
    iterable of dicts."""
    if isinstance(grid, dict):
        names = list(grid)
        values = [v if isinstance(v, (list, tuple)) else [v] for v in grid.values()]
        return [dict(zip(names, combo)) for combo in itertools.product(*values)]
    return [dict(point) for point in grid]


def _check(points, model):
    """Refuses, before any point is computed, a grid that is wrong as a whole: a keyword or a
    value's type that a Problem (or capsim.tube) does not take (TypeError), or a value refused
    at every point (ValueError). A value refused at some points only stays a row of status
    "invalid"."""
    refused = []
    for keywords in points:
        try:
            Problem(**keywords) if model == "free" else check_tube_keys(**keywords)
        except TypeError:
            raise
        except ValueError as e:
            refused.append(e)
    if points and len(refused) == len(points):
        raise refused[0]


def _key(keywords, model):
    tagged = keywords if model == "free" else dict(keywords, _model=model)
    text = json.dumps(tagged, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def solve_point(keywords, max_seconds=None):
    """The row of one point: its steady state (as `capsim steady`) or why there is none.
    Status: "steady", "unstable", "stability unknown", "no steady state", "failed" (a time
    limit) or "invalid" (a keyword refused: the reason names it)."""
    start = time.perf_counter()
    row = dict.fromkeys(COLUMNS)
    try:
        state = Problem(**keywords).steady(max_seconds=max_seconds)
    except (ValueError, TypeError) as e:
        row.update(status="invalid", reason=str(e))
    except RuntimeError as e:
        reason = str(e)
        row.update(status="failed" if reason.startswith(("stopped", "interrupted"))
                   else "no steady state", reason=reason)
    else:
        modes = state.unstable_modes
        row.update(
            status="stability unknown" if modes is None else ("steady" if modes == 0
                                                               else "unstable"),
            reason=state.reason, deformation=state.deformation,
            taylor_deformation=state.taylor_deformation, max_stretch=state.max_stretch,
            equator_tension=state.equator_tension, unstable_modes=modes)
    row["wall_seconds"] = time.perf_counter() - start
    row["resumed"] = False
    return row


def solve_tube_point(keywords, max_seconds=None):
    """The row of one point of a tube sweep: the steady motion of ``capsim.tube(**keywords)``
    (its time limit ``max_seconds`` unless the point sets its own). Status: "steady",
    "failed" (the branch stopped short, or a time limit) or "invalid" (a keyword refused)."""
    start = time.perf_counter()
    row = dict.fromkeys(TUBE_COLUMNS)
    if max_seconds is not None:
        keywords = {"max_seconds": max_seconds, **keywords}
    try:
        t = tube(**keywords)
    except (ValueError, TypeError) as e:
        row.update(status="invalid", reason=str(e))
    else:
        row.update({name: getattr(t, name) for name in TUBE_COLUMNS[:9]})
    row["wall_seconds"] = time.perf_counter() - start
    row["resumed"] = False
    return row


def _save(store, keywords, row, model):
    path = store / f"point-{_key(keywords, model)}.json"
    aside = path.with_suffix(".partial")
    aside.write_text(json.dumps({"keywords": keywords, "row": row}, sort_keys=True))
    os.replace(aside, path)


def _load(store, keywords, model):
    path = store / f"point-{_key(keywords, model)}.json"
    if not path.exists():
        return None
    record = json.loads(path.read_text())
    if record.get("keywords") != keywords:
        return None
    return dict(record["row"], resumed=True)


def sweep(grid, *, model="free", client=None, store=None, max_seconds=None):
    """Steady states over a grid; returns a pandas DataFrame, one row per point in grid order:
    the point's keywords, then status, reason, deformation (the paper's D),
    taylor_deformation, max_stretch, equator_tension (units E_s; None for a drop),
    unstable_modes, wall_seconds and resumed (True for a row read from the store). With
    model="tube" each point is ``capsim.tube(**keywords)`` (a grid over confinement and ca_g,
    say) and the columns after the keywords are status, reason, velocity (U/V),
    extra_pressure_drop and extra_pressure_drop_reciprocal (Δp⁺ R/μV), length (L/2a), width,
    gap, compression, wall_seconds and resumed.

    grid: a dict of Problem keywords to lists of values (their Cartesian product), e.g.
        ``{"law": ["neo-hookean", "drop"], "ca": [0.02, 0.04], "nodes": 16}``, or a list of
        keyword dicts.
    client: a ``dask.distributed.Client`` (a LocalCluster, or dask-jobqueue's SLURMCluster:
        the same code); each point is one task. None computes here, point after point.
    store: a directory; every finished point is saved there as it completes (a file per
        point, written whole or not at all), and a rerun with the same store computes only
        the points it lacks. A task that failed (a worker lost) is reported with its reason
        and not stored, so a rerun retries it.
    max_seconds: the time limit of each point (default that of Problem.steady, 900 s).

    Raises TypeError for a keyword (or a value's type) that a Problem does not take and
    ValueError for a value refused at every point, before any point is computed; a value
    refused at some points only is a row of status "invalid" with the reason.
    """
    import pandas as pd

    if model not in MODELS:
        raise ValueError(f"invalid model = {model!r}: expected one of {', '.join(MODELS)}")
    solve, columns = (solve_point, COLUMNS) if model == "free" else (solve_tube_point, TUBE_COLUMNS)
    points = _points(grid)
    _check(points, model)
    store = Path(store) if store is not None else None
    if store is not None:
        store.mkdir(parents=True, exist_ok=True)
    rows = [(_load(store, kw, model) if store is not None else None) for kw in points]
    todo = [i for i, row in enumerate(rows) if row is None]
    if client is None:
        for i in todo:
            rows[i] = solve(points[i], max_seconds)
            if store is not None:
                _save(store, points[i], rows[i], model)
    else:
        from distributed import as_completed

        futures = {client.submit(solve, points[i], max_seconds, pure=False): i for i in todo}
        for future in as_completed(futures):
            i = futures[future]
            if future.status == "finished":
                rows[i] = future.result()
                if store is not None:
                    _save(store, points[i], rows[i], model)
            else:
                row = dict.fromkeys(columns)
                row.update(status="failed", reason=f"task failed: {future.exception()!r}",
                           resumed=False)
                rows[i] = row
    names = list(dict.fromkeys(k for kw in points for k in kw))
    table = [{**{k: kw.get(k) for k in names}, **row} for kw, row in zip(points, rows)]
    return pd.DataFrame(table, columns=names + columns)
