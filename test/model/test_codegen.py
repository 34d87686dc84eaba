"""The committed kernels are exactly what the symbolic derivation generates (no hand edits,
no stale file): by the file's derivation stamp in the default run, by regenerating (about a
minute of sympy common-subexpression elimination) in the long run."""
import pytest

from tplatform_core.model import codegen


def test_generated_module_carries_the_stamp_of_the_current_derivation():
    assert codegen.stamp_problem(codegen.GENERATED.read_text(), *codegen.derivation()) is None, (
        'model/_generated.py is stale or edited; run `python -m tplatform_core.model.codegen` '
        'and commit the result')


def test_the_stamp_tells_a_hand_edit_and_a_changed_derivation(tmp_path):
    source = tmp_path / 'derivation.py'
    source.write_text('x = 1\n')
    generated = codegen.generated_text('"""header (sympy {sympy})"""\n', [], [source], ['a b'])
    assert codegen.stamp_problem(generated, [source], ['a b']) is None
    assert 'by hand' in codegen.stamp_problem(generated.replace('header', 'hdr'), [source], ['a b'])
    assert 'no derivation stamp' in codegen.stamp_problem('"""header"""\n', [source], ['a b'])
    assert 'derivation' in codegen.stamp_problem(generated, [source], ['a c'])
    source.write_text('x = 2\n')
    assert 'derivation' in codegen.stamp_problem(generated, [source], ['a b'])


@pytest.mark.long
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
