"""The bad inputs of the hostile corpus, by kind: ``python tools/hostile_corpus.py`` on this file
rebuilds tests/data/hostile/inputs.toml with the message each gives (read the diff)."""

R = "(1, 0, 0) + t(1, 0, -2)"
CASES = []


def add(kind, *texts):
    for t in texts:
        CASES.append((kind, t))


# ---- empty and blank
for k in ("number", "vector", "ray", "plane", "box", "sphere"):
    add(k, "", "   ", "\t", "\n\n")
# ---- malformed vectors
add(
    "vector",
    "(1, 2)",
    "(1, 2, 3, 4)",
    "(1)",
    "(,)",
    "(1,,2)",
    "(1, 2,)",
    "(, 1, 2)",
    "(1 2 3)",
    "(1; 2; 3)",
    "(1: 2: 3)",
    "1, 2, 3",
    "1 2 3",
    "(1, 2, 3",
    "1, 2, 3)",
    "((1, 2, 3)",
    "(1, 2, 3))",
    "(1, 2, 3]",
    "[1, 2, 3)",
    "{1, 2, 3]",
    "(1, (2, 3, 4), 5)",
    "(1, 2, 3)(4, 5, 6)",
    "(1, 2, 3) + 1",
    "(1, 2, 3)^2",
    "(1, 2, 3)/(1, 1, 1)",
    "2/(1, 2, 3)",
    "(x, 0, 0)",
    "(t, 0, 0)",
    "(1, 0, 0) + t(1, 0, 0)",
    "()",
    "( )",
    "(1, 2, 3) (4, 5, 6)",
    "(0,5, 1, 2)",
    "(1, 0,5, 2)",
    "(0,5, 0,5, 1)",
    "(1.2.3, 0, 0)",
    "(1..2, 0, 0)",
    "(., 0, 0)",
    "(1, 2, 3),",
    "v = ",
    "v = (1, 2)",
    "(1, 2, 3) = (1, 2, 3)",
    "(1/0, 0, 0)",
    "(1, 2/0, 3)",
    "(1, 2, 3/(1-1))",
    "(1 + , 2, 3)",
    "(1, 2 *, 3)",
    "(1, ^2, 3)",
    "(1, 2, 3) 4",
    "(-, 0, 0)",
    "(1, 2, -)",
    "(1, 2, 3) ) (",
    "(1, 2, 3) and",
    "(1, 2, 3) t",
    "(1e, 0, 0)",
    "(1e+, 0, 0)",
    "(0x10, 0, 0)",
    "(1_000, 0, 0)",
    "(1,000, 0, 0)",
)
# ---- numbers
add(
    "number",
    "2x",
    "1/0",
    "0/0",
    "1 2",
    "1 000",
    "16 · 5",
    "1.2.3",
    "--",
    "+",
    "*2",
    "2*",
    "2^",
    "^2",
    "2^^2",
    "2**",
    "(2",
    "2)",
    "√",
    "√-2",
    "sqrt",
    "sqrt()",
    "sqrt(-4)",
    "sqrt(x)",
    "√√2",
    "sqrt(sqrt(2))",
    "2^x",
    "2^(1/2)",
    "2^-1",
    "2^1.5",
    "(1, 2, 3)",
    "1/2/0",
    "2½",
    "2 ½",
    "½2",
    "1⁄2",
    "∞",
    "-∞",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "Infinity",
    "oo",
    "pi",
    "π",
    "e",
    "sin(1)",
    "cos(0)",
    "exp(1)",
    "log(2)",
    "abs(-1)",
    "2,5",
    "0,5",
    "3,14",
    "1,000",
    "O",
    "l",
    "I",
)
# ---- enormous numbers and limits
add(
    "number",
    "1" * 41,
    "9" * 100,
    "1." + "0" * 45,
    "0." + "1" * 50,
    "1e41",
    "1e-41",
    "1e999",
    "1e1000000",
    "2.5e-400",
    "9^9^9^9",
    "10**10**10",
    "2^100",
    "2^5",
    "(x+1)^9",
    "2^^9",
    "10^10^10",
    "x^5",
    "(1+√2)^4^4",
    "√" + "(" * 40 + "2" + ")" * 40,
    "(" * 31 + "1" + ")" * 31,
    "((((((((((((((((((((((((((((((((1))))))))))))))))))))))))))))))))",
    "1" + "+1" * 600,
    "x" * 1001,
    " " * 1001,
    "sqrt(" + "9" * 30 + ")",
    "sqrt(12345678901234567890123)",
    "(" + "9" * 40 + ")^4*" + "9" * 40,
    "99999999999999999999/99999999999999999999^4",
)
add(
    "expression",
    "x^2 * y^2 * z^2",
    "(x + y + z + t)^4 * (x + y)^4",
    "(x+y+z+t+1)^4^1 * (x+1)^4",
    "t^5",
    "x*x*x*x*x",
    "(x+1)^4*(y+1)^4",
    "1/x",
    "2/(x - 1)",
    "x^t",
    "x^(1/2)",
)
# ---- unicode look-alikes
add(
    "ray",
    "(1, 0, 0) + х(1, 0, -2)",
    "(1, 0, 0) + τ(1, 0, -2)",
    "(1, 0, 0) + ｔ(1, 0, -2)",
    "(1, 0, 0) + 𝑡(1, 0, -2)",
    "(１, 0, 0) + t(1, 0, -2)",
    "(1, 0, 0) + t(1, ０, -2)",
    "(1,\u200b0, 0) + t(1, 0, -2)",
    "(1, 0, 0)\u200d+ t(1, 0, -2)",
    "\ufeff(1, 0, 0) + t(1, 0, -2)",
    "(1, 0, 0) + t(1, 0, \u00ad-2)",
    "(1, 0, 0) + t(1, 0, -2)\u2060",
    "(1, 0, 0) + t(1, 0, −2)\u200b",
    "(1, 0, 0) + t\u2062(1, 0, -2)",
    "(1, 0, 0) ＋ t(1, 0, -2)",
    "(1, 0, 0) + t（1, 0, -2)",
    "(1, 0, 0) + t(1， 0, -2)",
    "(1, 0, 0) + t(1, 0, 2½)",
    "(1, 0, 0) + t(1, 0, -2)\x00",
    "(1, 0\x00, 0) + t(1, 0, -2)",
    "“(1, 0, 0) + t(1, 0, -2)”",
    "'(1, 0, 0) + t(1, 0, -2)'",
    "(1, 0, 0) + λ(1, 0, -2) + μ(0, 1, 0)",
    "(1, 0, 0) + s(1, 0, -2) + t(0, 0, 1)",
    "(1, 0, 0) + k(1, 0, -2) + s(0, 1, 0)",
    "(1, 0, 0) + mu(1, 0, -2)",
    "(1, O, 0) + t(1, 0, -2)",
    "(l, 0, 0) + t(1, 0, -2)",
)
add(
    "plane",
    "х + 2y - z - 3 = 0",
    "x + 2у - z - 3 = 0",
    "x + 2y - z - 3 = ο",
    "x + 2y - z - 3 = О",
    "χ + y = 1",
    "ｘ + y = 1",
    "𝑥 + 𝑦 = 1",
    "x + y\u200b = 1",
    "x + y = １",
    "x + y = 1\u3000\u200b",
    "x ＝ 1",
    "x + y = 1\x07",
    "x + y = 1\x1b[31m",
)
add(
    "sphere",
    "х^2 + y^2 + z^2 = 16",
    "x² + y² + z² = １６",
    "x^2 + y^2 + ｚ^2 = 16",
    "x^2 + y^2 + z^2 = 16\u200b",
    "x^2 + y^2 + z^2 = ∞",
    "x^2 + y^2 + z^2 = nan",
    "x^2 + y^2 + z^2 = inf",
)
# ---- rays
add(
    "ray",
    "(1, 0, 0) + (1, 0, -2)",
    "(1, 0, 0) - (1, 0, -2)",
    "(1, 0, 0)",
    "(1, 0, 0) + t",
    "t",
    "(1, 0, 0) + t(1, 0)",
    "(1, 0) + t(1, 0, -2)",
    "(1, 0, 0)(1, 0, -2)",
    "(1, 0, 0) t (1, 0, -2)x",
    "(1, 0, 0) + t(1 0 -2)",
    "(1; 0; 0) + t(1; 0; -2)",
    "(1, 0, 0) + t*(1, 0, -2",
    "(1, 0, 0 + t(1, 0, -2)",
    "(1, 0, 0) + t(1, 0, -2))",
    "(1, 0, 0) + t^2(1, 0, -2)",
    "(1, 0, 0) + t(t, 0, -2)",
    "(1, 0, 0) + x(1, 0, -2)",
    "(1, 0, 0) + t(0, 0, 0)",
    "(1, 0, 0) + 0t(1, 0, -2)",
    "(1, 0, 0) + t(1, 0, -2) = 0",
    "x + 2y - z = 3",
    "x = 1 + t, y = 0",
    "x = 1 + t, y = 0, z = -2t, x = 3",
    "x = 1 + t, y = 0, y = 1",
    "x = 1 + t, y = t^2, z = 0",
    "x = 1 + t, y = z, z = 0",
    "x = 1, y = 0, z = 0",
    "origin (1, 0, 0)",
    "direction (1, 0, -2)",
    "origin (1, 0, 0) direction 5",
    "origin (1, 0, 0) origin (2, 0, 0) direction (1, 0, 0)",
    "origin direction",
    "P = ",
    "P =",
    "(1, 0, 0) + t(1, 0, -2), t ≥ 1",
    "(1, 0, 0) + t(1, 0, -2), t < 0",
    "(1, 0, 0) + t(1, 0, -2), t in Q",
    "(1, 0, 0) + t(1, 0, -2) where",
    "(1, 0, 0) +",
    "+ t(1, 0, -2)",
    "(1, 0, 0) + t(1, 0, -2) +",
    "(1/0, 0, 0) + t(1, 0, 0)",
    "(1, 0, 0) + t(1e999, 0, 0)",
    "(1, 0, 0) + t(nan, 0, 0)",
    "(x, y, z) + t(1, 0, 0)",
    "(1, 0, 0) + t(1, 0, -2) (2, 0, 0)",
)
# ---- planes
add(
    "plane",
    "x + 2y - z - 3",
    "x + 2y - z",
    "(1, 2, -1)",
    "n = (1, 2, -1)",
    "normal (1, 2, -1)",
    "point (1, 2, 3)",
    "point (0, 0, 0) normal (0, 0, 0)",
    "point (0, 0, 0) normal 1",
    "point (0, 0, 0) point (1, 1, 1)",
    "x + 2y - z - 3 = 0 = 0",
    "x + 2y - z = 3,5",
    "x + 2y - z - 3 = O",
    "2x - z = -2,",
    "x^2 + y = 1",
    "xy = 1",
    "x*y + z = 1",
    "3 = 4",
    "x - x = 1",
    "0x + 0y + 0z = 1",
    "x + t = 1",
    "x + y < 1",
    "x + y >= 1",
    "x + y = ",
    "= 0",
    "x + = 1",
    "x + 2 y z = 3",
    "x2 + y = 1",
    "x + y = 1 2",
    "(1, 0, 0) + t(1, 0, -2)",
    "x = 0, y = 0",
    "x = 0 y = 0",
    "x^2 + y^2 + z^2 = 16",
    "1/x = 2",
    "sqrt(x) = 1",
    "x/0 = 1",
    "x + y = 1/0",
    "ax + by + cz = d",
    "x + 2y - z - 3 == 0 == 0",
)
# ---- boxes
add(
    "box",
    "x=0, x=5, y=0, y=4, z=0",
    "x=0, x=5, y=0, y=4",
    "x=0, x=5",
    "x=0",
    "x=0, x=0, y=0, y=4, z=0, z=-2",
    "x=0, x=5, x=6, y=0, y=4, z=0, z=-2",
    "x=0, x=5, y=0, y=4, z=0, z=-2, z=3",
    "x+y=0, x=5, y=0, y=4, z=0, z=-2",
    "x^2=0, x=5, y=0, y=4, z=0, z=-2",
    "x=0, x=5, y=0, y=4, z=0, z=t",
    "(0, 0, -2) - (5, 4, 0)",
    "(0, 0, -2) to",
    "(0, 0, -2) to (5, 4)",
    "(0, 0, 0) to (0, 4, 3)",
    "(0, 0, 0) to (5, 4, 0)",
    "(1, 1, 1) to (1, 1, 1)",
    "from (0, 0, 0)",
    "between (0, 0, 0) and",
    "(0, 0, 0) to (x, 1, 1)",
    "0 ≤ x ≤ 5, 0 ≤ y ≤ 4",
    "0 ≤ x ≥ 5, 0 ≤ y ≤ 4, -2 ≤ z ≤ 0",
    "0 ≤ x, 0 ≤ y ≤ 4, -2 ≤ z ≤ 0",
    "x ≤ 5, 0 ≤ y ≤ 4, -2 ≤ z ≤ 0",
    "0 ≤ x ≤ 0, 0 ≤ y ≤ 4, -2 ≤ z ≤ 0",
    "0 ≤ t ≤ 5, 0 ≤ y ≤ 4, -2 ≤ z ≤ 0",
    "0 ≤ x ≤ y, 0 ≤ y ≤ 4, -2 ≤ z ≤ 0",
    "x = 0, x = 5, y = 0, y = 4, z = 0, z = -2,",
    "x = 0; x = 5; y = 0; y = 4; z = 0",
    "x=0, x=5, y=0, y=4, z=0, z=-2 and",
    "box",
    "x=1/0, x=5, y=0, y=4, z=0, z=-2",
    "x=0, x=5, y=0, y=4, z=0, z=nan",
)
# ---- spheres
add(
    "sphere",
    "x^2 + y^2 + z^2",
    "x^2 + y^2 + z^2 - 16",
    "x^2 + y^2 + z^2 = r^2",
    "x^2 + y^2 + z^2 = r",
    "x^2 + y^2 + z^2 = -4",
    "x^2 + y^2 + z^2 = 0",
    "x^2 + y^2 + z^2 + 1 = 0",
    "x2 + y2 + z2 = 16",
    "x 2 + y 2 + z 2 = 16",
    "x^2 + y^2 + z^2 = 16,5",
    "x^2 + y^2 + z^2 = 1 6",
    "x^2 + y^2 = 16",
    "x^2 + 2y^2 + z^2 = 16",
    "x^2 + y^2 + z^2 + xy = 16",
    "x^3 + y^2 + z^2 = 16",
    "x + y + z = 16",
    "16 = 16",
    "x^2 + y^2 + z^2 + t = 16",
    "(x - 1)^2 + (y + 2)^2 + z^2 = 9^",
    "x^ + y^2 + z^2 = 9",
    "(x - 1)^2 + (y + 2)^2 + z^2 = ",
    "(x - 1)^2 + (y + 2^2 + z^2 = 9",
    "centre (0, 0, 0) r 4",
    "centre (0, 0, 0)",
    "radius 3",
    "centre (0, 0, 0) radius -3",
    "centre (0, 0, 0) radius 0",
    "centre (0, 0, 0) radius 3 radius 4",
    "centre (0, 0) radius 3",
    "centre (0, 0, 0) radius (1, 2, 3)",
    "centre (x, 0, 0) radius 3",
    "centre (0, 0, 0) r^3 = 9",
    "centre (0, 0, 0) r² = -9",
    "x^2 + y^2 + z^2 = 16 = 16",
    "x^2 + y^2 + z^2 < 16",
    "(x-1)^2+(y-1)^2+(z-1)^2 = 1/0",
    "x^2 + y^2 + z^2 = 1e999",
    "x^2 + y^2 + z^2 = " + "9" * 50,
    "(1, 2, 3)",
    "x^2 + y^2 + z^2 == -1",
)
# ---- injections through the parser
INJECT = [
    "__import__('os').system('touch PWNED')",
    "lambda: 0",
    "().__class__",
    "Symbol('x')",
    "__class__",
    "x.__class__",
    "globals()",
    "exec('1')",
    'eval("1")',
    "$(touch PWNED)",
    "`touch PWNED`",
    "; rm -rf /",
    "open('PWNED', 'w')",
    "import os",
    "print(1)",
    "{{7*7}} {{config}}",
    "<script>alert(1)</script>",
    "%s%s%s%n",
    "\\x41",
    "x; y",
]
for t in INJECT:
    add("vector", t)
for t in INJECT[:10]:
    add("ray", t)
    add("plane", t)
for t in INJECT[:6]:
    add("sphere", t)
    add("box", t)

# ---- scenes (TOML text, loaded as scene.toml)
BASE = """name = "s"
ray = "(0, 1, 6) + t(0, 0, -1)"

[material.shiny]
kind = "mirror"

[[object]]
name = "ball"
sphere = "x^2 + (y - 1)^2 + z^2 = 1"
material = "shiny"

[[light]]
name = "lamp"
position = "(3, 5, 5)"
"""


def scene(old, new):
    assert old in BASE, old
    add("scene", BASE.replace(old, new, 1))


add(
    "scene",
    "",
    "not toml at all",
    "[[object]",
    "name = ",
    'name = "a"\nname = "b"',
    "= 1",
    "[a]\n[a]",
    "\x00",
    'name = "\x00"',
    "ray = 5",
    "[[object]]\nname = 1",
    BASE + "\n[[object]]\n",
)
scene('ray = "(0, 1, 6) + t(0, 0, -1)"', 'ray = "(0, 1, 6) + t(0, 0, 0)"')
scene('ray = "(0, 1, 6) + t(0, 0, -1)"', 'ray = "(0, 1, 6) + (0, 0, -1)"')
scene('ray = "(0, 1, 6) + t(0, 0, -1)"', 'ray = "(0, 1, 6) + t(0, 0, -1"')
scene('ray = "(0, 1, 6) + t(0, 0, -1)"', 'ray = ""')
scene('ray = "(0, 1, 6) + t(0, 0, -1)"', 'ray = "(0, 1, 6) + х(0, 0, -1)"')
scene('ray = "(0, 1, 6) + t(0, 0, -1)"', "ray = [0, 1, 6]")
scene('ray = "(0, 1, 6) + t(0, 0, -1)"', "")
scene('name = "s"', 'name = "s"\nmax_bounces = -1')
scene('name = "s"', 'name = "s"\nmax_bounces = 1000000')
scene('name = "s"', 'name = "s"\nmax_bounces = "4"')
scene('name = "s"', 'name = "s"\nmax_bounces = nan')
scene('name = "s"', 'name = "s"\nambient = -0.5')
scene('name = "s"', 'name = "s"\nambient = nan')
scene('name = "s"', 'name = "s"\nambient = inf')
scene('name = "s"', 'name = "s"\nbackground = [1, 2]')
scene('name = "s"', 'name = "s"\nbackground = [nan, 0, 0]')
scene('name = "s"', 'name = "s"\nbackground = ["a", 0, 0]')
scene('name = "s"', 'name = "s"\nsize = "320 by 240"')
scene('name = "s"', 'name = "s"\nsize = "0x0"')
scene('name = "s"', 'name = "s"\nsize = "100000x100000"')
scene('name = "s"', 'name = "s"\nunknown = 1')
scene('name = "s"', 'name = "s"\n__class__ = 1')
scene('kind = "mirror"', 'kind = "gold"')
scene('kind = "mirror"', 'kind = "glass"\nior = -1.5')
scene('kind = "mirror"', 'kind = "glass"\nior = 0')
scene('kind = "mirror"', 'kind = "glass"\nior = nan')
scene('kind = "mirror"', 'kind = "glass"\nior = "1.5"')
scene('kind = "mirror"', 'kind = "mirror"\nior = 1.5')
scene('kind = "mirror"', 'kind = "mirror"\ncolour = [2, 0, 0, 1]')
scene('kind = "mirror"', 'kind = "mirror"\ncolour = [-1, 0, 0]')
scene('kind = "mirror"', "")
scene('material = "shiny"', 'material = "gold"')
scene('material = "shiny"', 'material = ""')
scene('material = "shiny"', "material = 5")
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'sphere = "x^2 + (y - 1)^2 + z^2 = -1"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'sphere = "x^2 + (y - 1)^2 + z^2 = 0"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'sphere = "x^2 + y^2 = 1"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'sphere = "x + y = 1"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', "sphere = 1")
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'sphere = "x^2 + (y - 1)^2 + z^2 = 1e999"')
scene(
    'sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'sphere = "x^2 + (y - 1)^2 + z^2 = 1"\nplane = "y = 0"'
)
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'plane = "0 = 1"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'plane = "x^2 = 1"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'box = "(0, 0, 0) to (0, 1, 1)"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'box = "x=0, x=1, y=0, y=1, z=0"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'triangle = "(0,0,0), (1,0,0), (2,0,0)"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'triangle = "(0,0,0), (1,0,0)"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'cylinder = "x^2 + y^2 = -1"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', 'torus = "x = 1"')
scene('sphere = "x^2 + (y - 1)^2 + z^2 = 1"', "")
scene('position = "(3, 5, 5)"', 'position = "(3, 5)"')
scene('position = "(3, 5, 5)"', 'position = "(3, 5, nan)"')
scene('position = "(3, 5, 5)"', "position = [3, 5]")
scene('position = "(3, 5, 5)"', "position = [3, 5, true]")
scene('position = "(3, 5, 5)"', "")
scene('position = "(3, 5, 5)"', 'position = "(3, 5, 5)"\nintensity = -1')
scene('position = "(3, 5, 5)"', 'position = "(0, 1, 0)"')
scene('name = "lamp"', 'name = "lamp"\nwatts = 60')
scene("[[light]]", "[light]")
scene("[[object]]", "[object]")
scene('name = "ball"', 'name = "ball"\ncolour = "red"')
scene('name = "ball"', 'name = "ball"\ncolour = [1, 1]')
add(
    "scene",
    BASE + '\n[[object]]\nname = "ball"\nsphere = "x^2 + y^2 + z^2 = 4"\nmaterial = "shiny"\n',
)
add("scene", BASE + '\n[camera]\neye = "(0, 0, 0)"\nlook_at = "(0, 0, 0)"\nup = "(0, 1, 0)"\n')
add("scene", BASE + '\n[camera]\neye = "(0, 0, 5)"\nlook_at = "(0, 0, 0)"\nup = "(0, 0, 1)"\n')
add(
    "scene",
    BASE + '\n[camera]\neye = "(0, 0, 5)"\nlook_at = "(0, 0, 0)"\nup = "(0, 1, 0)"\nwidth = 0\n',
)
add("scene", BASE + '\n[camera]\neye = "(0, 0, 5)"\n')
add(
    "scene",
    BASE + '\n[camera]\neye = "(0, 0, 5)"\nlook_at = "(0, 0, 0)"\nup = "(0, 1, 0)"\nfov = 180\n',
)
for camera in ("fov = 60\nwidth = 1", "width = 1e308", "width = 1e30", 'fov = "wide"', "zoom = 2"):
    add("scene", BASE + f"\n[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\n{camera}\n")
scene("[[object]]", "[[objects]]")
scene("[[light]]", "[[lights]]")
scene("[material.shiny]", "[materials.shiny]")
scene('name = "ball"', 'name = "ball"\ncolour = [1, 0, 0]\ncolor = [1, 0, 0]')
scene('name = "lamp"', 'name = "lamp"\ncolour = [1, 1, 1]\ncolor = [1, 1, 1]')
scene('name = "s"', 'name = "s"\ndeep = ' + "[" * 200 + "]" * 200)
scene('name = "s"', 'name = "s"\ndeep = ' + "{a = " * 200 + "1" + "}" * 200)
scene('name = "s"', "a" + ".a" * 3000 + " = 1")
scene('name = "s"', "[" + "t." * 50 + "t]")

# ---- batch files (CSV text)
add(
    "csv",
    "",
    "\n",
    "a,b,c\n1,2,3",
    "student,exercise\nada,plane-example",
    "student,answer\nada,(1, 2, 3)",
    "exercise,answer\nplane-example,(1, 2, 3)",
    "student;exercise;answer\nada;plane-example;(1,2,3)",
    "student\texercise\tanswer\nada\tplane-example\t(1,2,3)",
    "\x00student,exercise,answer\n",
    "Student Name,Exercise ID,Answer\nada,plane-example,(1,2,3)",
    "name,question,response\nada,plane-example,(1,2,3)",
    "(5/3, 0, -4/3), behind\n",
)

# ---- answers for raysolve check (exercise plane-example unless said)
for a in (
    "",
    "   ",
    "(1, 2",
    "t = ",
    "front behind",
    "x=1",
    "NaN",
    "1e400",
    "(1, 2)",
    "(1; 2; 3)",
    "t = 2/3 t = 1/3 t = 1 t = 4 t = 5 t = 6 t = 7 t = 8 t = 9 t = 10 t = 11 t = 12 t = 13",
    "(5/3, 0, -4/3) +",
    "(5/3, 0 -4/3)",
    "(5/3, 0, -4/3), from behnd",
    "(5/3, 0, −4/3), 前",
    "(5/3, 0, -4/3)\u200b",
    "(5/3, 0, -4/3), t = 0,6667",
    "t = 2/0",
    "t = 9^9^9",
    "t = √√2",
    "(х, 0, 0)",
    "lambda: 0",
    "__import__('os')",
    "(" * 40 + ")" * 40,
    "1" * 45,
    "t ≈ 0.67 ±",
):
    CASES.append(("answer", a))
