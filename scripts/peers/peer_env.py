"""One virtual environment per peer script, under target/peers/, created on first use.

A peer script calls `ensure(NAME, PACKAGES, __file__)` before importing its packages: outside
target/peers/NAME it creates that environment (python -m venv, then pip install PACKAGES from
PyPI) when missing and re-executes the script inside it with the same arguments.
"""
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def ensure(name: str, packages: list[str], script: str) -> None:
    venv = ROOT / "target" / "peers" / name
    if pathlib.Path(sys.prefix).resolve() == venv.resolve():
        return
    python = venv / "bin" / "python"
    if not python.exists():
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        subprocess.run([str(python), "-m", "pip", "install", "-q", *packages], check=True)
    os.execv(str(python), [str(python), script, *sys.argv[1:]])
