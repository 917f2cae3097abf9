#!/usr/bin/env python3
"""Writes COUNT mutants of the fuzz corpus's TOML scenarios into DIR (deterministic from SEED):
numbers replaced by extreme values or scaled by powers of ten, lines dropped, doubled and
swapped -- the operators of tests/it/fuzzed.rs. Usage: mutants.py DIR COUNT [SEED]"""
import pathlib
import random
import sys

EXTREMES = ["0", "-0.0", "-1", "1e-300", "5e-324", "1e308", "-1e308", "4294967295", "1e20",
            "1e6", "0.001", "18446744073709551615", '""', "[]"]


def scaled(word, rng):
    try:
        v = float(word.rstrip(","))
    except ValueError:
        return word
    return f"{v * 10.0 ** rng.randrange(-20, 20):e}"


def mutate(text, rng):
    lines = text.splitlines()
    for _ in range(1 + rng.randrange(3)):
        if not lines:
            break
        i = rng.randrange(len(lines))
        op = rng.randrange(5)
        if op == 0 and "=" in lines[i]:
            key = lines[i].split("=", 1)[0]
            lines[i] = f"{key}= {rng.choice(EXTREMES)}"
        elif op == 1:
            del lines[i]
        elif op == 2:
            lines.insert(i, lines[i])
        elif op == 3:
            j = rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
        else:
            lines[i] = " ".join(scaled(w, rng) for w in lines[i].split(" "))
    return "\n".join(lines) + "\n"


def main():
    out, count = pathlib.Path(sys.argv[1]), int(sys.argv[2])
    rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 1)
    corpus = pathlib.Path(__file__).resolve().parent.parent / "fuzz" / "corpus" / "scenario"
    seeds = [p.read_text() for p in sorted(corpus.glob("*.toml"))]
    out.mkdir(parents=True, exist_ok=True)
    for k in range(count):
        (out / f"m{k:05}.toml").write_text(mutate(seeds[k % len(seeds)], rng))


if __name__ == "__main__":
    main()
