"""Controllers by name: the built-in ones (BUILT_IN) and a user's ``MODULE:CLASS`` or
``path/to/file.py:CLASS``; building one for a setup and trying it once before a flight. No ROS.
The demo, the campaign, the bench and the controller node find their controller here.
"""
from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path

from fwuav_sim.model.params import ParameterError

from fwuav_mpc.control.controller import (Controller, ControllerError, ControlSetup, MpcController, OpenLoop, one_line,
                                          compute_checked)
from fwuav_mpc.control.learned import LearnedController
from fwuav_mpc.control.realtime import RealTimeMpc

#: The controllers named by a word; any other is MODULE:CLASS or path/to/file.py:CLASS.
BUILT_IN: dict[str, type] = {"mpc": MpcController, "open-loop": OpenLoop, "rt-mpc": RealTimeMpc,
                             "learned": LearnedController}
#: The controller of the demo, the campaign and the controller node when none is named: the real-time MPC,
#: which meets every floor of the two-period descent (mpc) at one period of compute (docs/mpc.md).
DEFAULT = "rt-mpc"


def _module_of(spec: str, where: str):
    """The module of a MODULE:CLASS or file.py:CLASS spec (imported once per process)."""
    if where.endswith(".py") or "/" in where:
        path = Path(where).expanduser().resolve()
        if not path.is_file():
            raise ControllerError(f"{spec}: no such file {where}")
        name = f"fwuav_user_controller_{abs(hash(str(path)))}"
        if name not in sys.modules:
            loader_spec = importlib.util.spec_from_file_location(name, path)
            module = importlib.util.module_from_spec(loader_spec)
            sys.modules[name] = module
            try:
                loader_spec.loader.exec_module(module)
            except BaseException:
                del sys.modules[name]
                raise
        return sys.modules[name]
    return importlib.import_module(where)


def load_controller(spec: str) -> type:
    """The controller class named by ``spec``: a built-in name (BUILT_IN), ``MODULE:CLASS`` (MODULE on
    the Python path) or ``path/to/file.py:CLASS``. ControllerError (one line) if it cannot be
    imported or is not a controller class (a class with a ``compute`` method)."""
    if spec in BUILT_IN:
        return BUILT_IN[spec]
    where, sep, cls_name = spec.rpartition(":")
    if not sep or not where or not cls_name:
        raise ControllerError(f"{spec!r}: expected one of {', '.join(BUILT_IN)}, MODULE:CLASS or "
                              f"path/to/file.py:CLASS")
    try:
        module = _module_of(spec, where)
    except ControllerError:
        raise
    except Exception as exc:  # a user's module: whatever it raises on import is reported in one line
        raise ControllerError(f"{spec}: cannot import {where} ({one_line(exc)})") from None
    cls = getattr(module, cls_name, None)
    if cls is None:
        raise ControllerError(f"{spec}: {where} has no {cls_name}")
    if not isinstance(cls, type) or not callable(getattr(cls, "compute", None)):
        raise ControllerError(f"{spec}: {cls_name} is not a controller (a class with a compute(boundary) "
                              f"method, e.g. a subclass of fwuav_mpc.control.controller.Controller)")
    return cls


def make_controller(spec: str, setup: ControlSetup, **options) -> Controller:
    """An instance of the controller ``spec`` for ``setup``; ``options`` go to its constructor."""
    cls = load_controller(spec)
    try:
        return cls(setup, **options)
    except (ControllerError, ParameterError):
        raise
    except Exception as exc:
        raise ControllerError(f"{spec}: {cls.__name__}(setup) failed ({one_line(exc)})") \
            from None


def dry_run(spec: str, setup: ControlSetup, **options) -> None:
    """Build ``spec`` and compute one period from the reference's own initial state, so that a
    controller that does not import, does not build, raises or returns a wrong schedule is refused
    (ControllerError) before a flight starts. Built-in controllers are only built."""
    controller = make_controller(spec, setup, **options)
    if spec in BUILT_IN:
        return
    try:
        compute_checked(controller, setup.boundary(0, 0.0, setup.orbit.state0), spec)
    except ControllerError:
        raise
    except Exception as exc:
        raise ControllerError(f"{spec}: compute raised {one_line(exc)}") from None
