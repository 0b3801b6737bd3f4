"""For tests of commands that need build/pyenv's PyPI packages (matplotlib, mcap, lcm): re-run the
test module under build/pyenv/bin/python when this interpreter lacks them (exit 77, skipped for
ctest, when there is no such environment: tools/fleet setup makes it), and check written PNGs."""

import importlib.util
import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
BUILD = Path(os.environ.get("FLEET_TEST_BUILD_DIR") or ROOT / "build")
PYENV_PYTHON = BUILD / "pyenv" / "bin" / "python"
SKIPPED = 77
_REEXEC_ENV = "FLEET_TEST_PYENV_REEXEC"


def require_modules(*modules):
    """Returns when every module imports; else re-executes the running test file under
    build/pyenv's python, or exits 77 saying what is missing."""
    if all(importlib.util.find_spec(name) for name in modules):
        return
    main = Path(sys.argv[0]).resolve()
    if PYENV_PYTHON.exists() and os.environ.get(_REEXEC_ENV) != "1":
        os.execve(str(PYENV_PYTHON), [str(PYENV_PYTHON), str(main), *sys.argv[1:]],
                  dict(os.environ, **{_REEXEC_ENV: "1"}))
    print(f"skipped: {', '.join(modules)} missing (no {PYENV_PYTHON}: run tools/fleet setup)")
    sys.exit(SKIPPED)


def assert_png(test, path, min_width=300, min_height=200):
    """`path` is a PNG that matplotlib reads back, of a sane size, with more than one colour."""
    import matplotlib.image

    data = Path(path).read_bytes()
    test.assertEqual(data[:8], b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG")
    image = matplotlib.image.imread(path)
    height, width = image.shape[:2]
    test.assertGreaterEqual(width, min_width, f"{path}: {width}x{height}")
    test.assertGreaterEqual(height, min_height, f"{path}: {width}x{height}")
    test.assertLessEqual(width * height, 4000 * 4000, f"{path}: {width}x{height}")
    test.assertGreater(float(image.max() - image.min()), 0.1, f"{path} is one colour")
    return width, height
