"""The study expression grammar against hand-computed values, and its bounds."""

import time

import pytest

from aerowrench.expressions import ExpressionError, evaluate

XY = {"x": 2.0, "y": 0.5}


@pytest.mark.parametrize(
    "text, value",
    [
        ("0.01*x", 0.02),
        ("0.05235987755982988*x", 0.10471975511965976),
        ("2*x + y", 4.5),
        ("x - y - 1", 0.5),  # left-associative
        ("x / y / 2", 2.0),
        ("-x**2", -4.0),  # power binds tighter than the sign
        ("2**3**2", 512.0),  # right-associative
        ("2**-1", 0.5),
        ("(x + y) * 2", 5.0),
        ("1e-3 + .5", 0.501),
        ("--x", 2.0),
        ("  3  ", 3.0),
    ],
)
def test_values(text, value):
    assert evaluate(text, XY) == value


@pytest.mark.parametrize(
    "text, message",
    [
        ("9**9**9**9", "is not a finite real number"),
        ("1e308*10", "not finite"),
        ("1/1e999", "the number 1e999 at character 3 is not finite"),
        ("x/(y-0.5)", "division by zero"),
        ("(-8)**(1/3)", "is not a finite real number"),
        ("__import__('os')", "unexpected"),
        ("x.real", "unexpected"),
        ("z", "unknown name 'z'"),
        ("(x", "missing ')'"),
        ("x y", "unexpected 'y'"),
        ("x +", "unexpected end"),
        ("(" * 30 + "x" + ")" * 30, "nested deeper than"),
        ("-" * 30 + "x", "nested deeper than"),
        ("x+" * 150 + "x", "longer than"),
    ],
)
def test_errors_name_the_expression(text, message):
    with pytest.raises(ExpressionError, match="expression '") as e:
        evaluate(text, XY)
    assert message in str(e.value)


def test_y_of_a_one_parameter_study_is_an_error():
    with pytest.raises(ExpressionError, match="unknown name 'y'"):
        evaluate("x + y", {"x": 1.0, "y": None})


def test_towers_are_bounded_in_time():
    start = time.monotonic()
    for text in ("9**9**9**9", "2**2**2**2**2**2**2**2**2**2", "(((9**9)**9)**9)**9"):
        with pytest.raises(ExpressionError):
            evaluate(text, XY)
    assert time.monotonic() - start < 1.0
