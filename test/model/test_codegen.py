"""The committed kernels are exactly what the symbolic derivation generates (no hand edits,
no stale file). Slow (about a minute of sympy common-subexpression elimination)."""
from tplatform_core.model import codegen


def test_generated_module_is_up_to_date():
    committed = codegen.GENERATED.read_text()
    regenerated = codegen.generate()
    assert regenerated.splitlines()[0] == committed.splitlines()[0], (
        'model/_generated.py was generated with another sympy version; regenerate it')
    assert regenerated == committed, (
        'model/_generated.py differs from the derivation in model/codegen.py; run '
        '`python -m tplatform_core.model.codegen` and commit the result')


def test_kernel_printer_expands_small_powers():
    import sympy as sp
    x = sp.Symbol('x')
    printer = codegen.KernelPrinter({'fully_qualified_modules': True, 'standard': 'python3'})
    assert printer.doprint(x ** 3) == '(x*x*x)'
    assert printer.doprint(x ** -2) == '(1.0/(x*x))'
    assert printer.doprint(sp.sqrt(x)) == 'math.sqrt(x)'
    assert printer.doprint(sp.Rational(6, 5) * x) == '(1.2)*x'
