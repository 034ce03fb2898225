"""Finding the meo Python package (docs/HOSTS.md, "Blender add-on"): importable as is (e.g.
installed into Blender's own site-packages), else from the add-on preference's folder, else from
$MEO_PYTHONPATH (folders separated by os.pathsep), else the copy inside the add-on
(site-packages/, as the add-on zip has it), else from a venv beside the add-on (`venv/` or
`.venv/` in the add-on's folder or the folder holding it: their lib/python3.*/site-packages)."""
import glob
import importlib
import os
import sys
from typing import List, Optional

_HERE = os.path.dirname(os.path.abspath(__file__))


def _venvs_beside() -> List[str]:
    out = []
    for base in (_HERE, os.path.dirname(_HERE)):
        for name in ("venv", ".venv"):
            out += sorted(glob.glob(os.path.join(base, name, "lib", "python3*", "site-packages")))
    return out

_meo = None


class MeoNotFound(RuntimeError):
    pass


def _candidates(pref_path: str) -> List[str]:
    out = []
    if pref_path:
        out.append(os.path.abspath(os.path.expanduser(pref_path)))
    out += [p for p in os.environ.get("MEO_PYTHONPATH", "").split(os.pathsep) if p]
    out.append(os.path.join(_HERE, "site-packages"))  # the add-on zip's own copy (make_addon_zip.py)
    return out + _venvs_beside()


def get(pref_path: str = "", pref_library: str = ""):
    """The meo module; raises MeoNotFound saying where it looked and why an import failed."""
    global _meo
    if _meo is not None:
        return _meo
    if pref_library and not os.environ.get("MEO_LIBRARY"):
        os.environ["MEO_LIBRARY"] = os.path.abspath(os.path.expanduser(pref_library))
    problems = []
    for folder in [None] + _candidates(pref_path):
        if folder is not None:
            if not os.path.isdir(os.path.join(folder, "meo")):
                problems.append("%s: no meo package there" % folder)
                continue
            if folder not in sys.path:
                sys.path.insert(0, folder)
        try:
            _meo = importlib.import_module("meo")
            return _meo
        except ImportError as e:
            if getattr(e, "name", None) == "meo" and folder is None:
                continue  # not importable as is: try the configured folders
            problems.append("%s: %s" % (folder or "import meo", e))
        except OSError as e:  # the package is there but libmeo.so did not load
            problems.append("%s: %s" % (folder or "import meo", e))
    raise MeoNotFound("meo Python package not found: pip install it, or set the add-on preference 'meo package "
                      "folder' (the folder holding meo/, e.g. <meo>/bindings/python or a venv's site-packages) or "
                      "$MEO_PYTHONPATH, or make a venv named venv beside the add-on; "
                      "$MEO_LIBRARY or the preference 'libmeo.so' names the library"
                      + (" (" + "; ".join(problems) + ")" if problems else ""))


def preferences(context) -> Optional[object]:
    addon = context.preferences.addons.get(__package__)
    return addon.preferences if addon is not None else None
