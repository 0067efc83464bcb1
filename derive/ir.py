"""The intermediate representation every kernel is written in, and the derivation machinery.

A kernel is a straight-line program over named, ordered argument groups:

    args    -> stages (named intermediate quantities, in order) -> outputs

Stages are what a derivation on paper names: the rays r1, r2 of eq 15, the cross
products of eq 14, the scale N. Jacobians are formed by the chain rule through the
stages (forward mode), so every partial derivative is itself a named stage
(``dN_dx`` = dN/dx) that the derivation documents can print and a student can follow,
and the emitted code reuses each partial instead of re-expanding it.

From a kernel, :func:`lower` builds a :class:`Program`: the assignments of one
emitted function after common-subexpression elimination, topologically ordered, with
each assignment marked *shared* when it depends only on the arguments that are
constant over a batch (the rotation of a model, not the point), so batched code
hoists it out of the loop.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import sympy as sp


@dataclass(frozen=True)
class Arg:
    """One named input group of a kernel.

    ``shape`` is (rows, cols); the group is stored row-major in C (``name[cols*i + j]``)
    and as trailing axes in numpy (``(..., rows, cols)``, or ``(..., rows)`` for a column,
    ``(...)`` for a scalar).
    """

    name: str
    symbols: tuple[sp.Symbol, ...]
    unit: str
    doc: str
    per_point: bool = False
    shape: tuple[int, int] | None = None

    @property
    def size(self) -> int:
        return len(self.symbols)

    @property
    def dims(self) -> tuple[int, ...]:
        """numpy trailing dimensions."""
        if self.shape is not None and self.shape[1] > 1:
            return self.shape
        return () if self.size == 1 else (self.size,)


@dataclass(frozen=True)
class Output:
    """One named value output; ``exprs`` are in terms of args and stage symbols."""

    name: str
    exprs: tuple[sp.Expr, ...]
    unit: str
    doc: str
    shape: tuple[int, int] | None = None

    @property
    def size(self) -> int:
        return len(self.exprs)

    @property
    def dims(self) -> tuple[int, ...]:
        if self.shape is not None and self.shape[1] > 1:
            return self.shape
        return () if self.size == 1 else (self.size,)


@dataclass(frozen=True)
class Jacobian:
    """A Jacobian block the native API returns: d(output)/d(args...), columns concatenated."""

    name: str
    of: str
    wrt: tuple[str, ...]
    doc: str = ""


@dataclass
class Form:
    """How a stage is evaluated, when the chain rule through its definition costs more.

    The kernel's stage keeps its definition (the documents print it, the benchmarks' peers
    get it); the emitted code computes the value as ``value`` through the named
    ``helpers`` (stages placed before it), and its derivatives from ``partials``: the
    partial derivatives of the stage as a function of the listed symbols (earlier stages
    or arguments), which must be complete -- the stage depends on nothing else. The
    chain rule then goes through them instead of through the definition, with the
    ``partial_helpers`` (named quantities the partials share, placed after the stage)
    computed once. Neither helpers nor partials are differentiated further.
    """

    helpers: list[tuple[sp.Symbol, sp.Expr]] = field(default_factory=list)
    value: sp.Expr | None = None
    partials: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)
    partial_helpers: list[tuple[sp.Symbol, sp.Expr]] = field(default_factory=list)


@dataclass
class Kernel:
    name: str
    family: str
    summary: str
    doc: str
    args: list[Arg]
    stages: list[tuple[sp.Symbol, sp.Expr]]
    outputs: list[Output]
    jacobians: list[Jacobian] = field(default_factory=list)
    latex: dict[sp.Symbol, str] = field(default_factory=dict)
    forms: dict[sp.Symbol, Form] = field(default_factory=dict)

    def written_stages(self) -> list[tuple[sp.Symbol, sp.Expr]]:
        """The value stages as the code computes them: each stage with a Form replaced by
        its helpers and its evaluated value."""
        out = []
        for s, e in self.stages:
            form = self.forms.get(s)
            if form is None:
                out.append((s, e))
            else:
                out.extend(form.helpers)
                out.append((s, e if form.value is None else form.value))
        return out

    def arg(self, name: str) -> Arg:
        return next(a for a in self.args if a.name == name)

    def output(self, name: str) -> Output:
        return next(o for o in self.outputs if o.name == name)

    def wrt_symbols(self, names: Sequence[str]) -> list[sp.Symbol]:
        return [s for n in names for s in self.arg(n).symbols]

    @property
    def batched(self) -> bool:
        return any(a.per_point for a in self.args)


# ----------------------------------------------------------------------------------
# Chain rule through the stages


def _is_atom(e: sp.Expr) -> bool:
    return e.is_Atom or (e.is_Mul and len(e.args) == 2 and e.args[0] == -1 and e.args[1].is_Atom)


@dataclass
class Derivation:
    """Values and derivative stages of a kernel w.r.t. a list of variables.

    ``stages`` interleaves each value stage with its derivative stages, in an order
    where every right-hand side refers only to earlier stages and to arguments.
    ``d[expr_key][v]`` gives the (atomic or stage-symbol) derivative of a stage.
    """

    stages: list[tuple[sp.Symbol, sp.Expr]]
    d: dict[sp.Symbol, dict[sp.Symbol, sp.Expr]]
    derivative_symbols: dict[sp.Symbol, tuple[sp.Symbol, sp.Symbol]]
    underived: set[sp.Symbol] = field(default_factory=set)  # stages nothing differentiates
    held: dict[sp.Symbol, list[sp.Symbol]] = field(default_factory=dict)  # partial -> what is held fixed

    def total(self, expr: sp.Expr, v: sp.Symbol) -> sp.Expr:
        """d(expr)/dv, with the stage symbols of expr depending on v through the chain rule."""
        assert not (expr.free_symbols & self.underived), expr.free_symbols & self.underived
        out = sp.diff(expr, v)
        for s in sorted(expr.free_symbols & self.d.keys(), key=str):
            dv = self.d[s].get(v)
            if dv is not None:
                out += sp.diff(expr, s) * dv
        return out


def derive(kernel: Kernel, wrt: Sequence[sp.Symbol]) -> Derivation:
    """Forward-mode chain rule through the kernel's stages, w.r.t. the symbols ``wrt``."""
    wrt = list(wrt)
    stage_syms = {s for s, _ in kernel.stages}
    d: dict[sp.Symbol, dict[sp.Symbol, sp.Expr]] = {}
    stages: list[tuple[sp.Symbol, sp.Expr]] = []
    names: dict[sp.Symbol, tuple[sp.Symbol, sp.Symbol]] = {}
    deriv = Derivation(stages, d, names)
    arg_syms = {a for g in kernel.args for a in g.symbols}

    def through(k: sp.Symbol, v: sp.Symbol) -> sp.Expr:
        """dk/dv for a symbol a Form's partials are taken w.r.t."""
        if k in arg_syms:
            return sp.Integer(1 if k == v else 0)
        return d[k].get(v, sp.Integer(0))

    # With Forms, a stage needs derivatives when an output, a Form's partials (as a key) or
    # a stage without a Form that needs them depends on it; the others (the cross products
    # a Form of N replaces, the elements of M under rays with a Form) get none. (Without
    # Forms every stage is differentiated, as before: dead partials are dropped by lower(),
    # but they take part in its CSE, so dropping them here would change the code.)
    needed = {x for o in kernel.outputs for e in o.exprs for x in e.free_symbols}
    if not kernel.forms:
        needed |= {s for s, _ in kernel.stages}
    for f in kernel.forms.values():
        needed |= set(f.partials)
    for s, e in reversed(kernel.stages):
        if s in needed and s not in kernel.forms:
            needed |= e.free_symbols
    for s, e in kernel.stages:
        form = kernel.forms.get(s)
        if form is not None:
            stages.extend(form.helpers)
            e = e if form.value is None else form.value
        stages.append((s, e))
        row: dict[sp.Symbol, sp.Expr] = {}
        if s not in needed:
            deriv.underived.add(s)
            d[s] = row
            continue
        partials: dict[sp.Symbol, sp.Expr] = {}
        if form is not None:
            keys = [k for k in form.partials if any(through(k, v) != 0 for v in wrt)]
            # The partial helpers these partials use (directly or through one another).
            used = {x for k in keys for x in form.partials[k].free_symbols}
            for h, he in reversed(form.partial_helpers):
                if h in used:
                    used |= he.free_symbols
            stages.extend((h, he) for h, he in form.partial_helpers if h in used)
            for k in keys:
                pk = form.partials[k]
                if not _is_atom(pk):
                    # A partial w.r.t. an argument that other keys depend on too (N's partial
                    # w.r.t. f through the right ray, with the left ray held) is not the
                    # total derivative: it gets a name of its own.
                    held = [k2 for k2 in keys if k2 != k and through(k2, k) != 0]
                    ps = sp.Symbol(f"d{s}_d{k}" + ("_held" if held else ""))
                    names[ps] = (s, k)
                    if held:
                        deriv.held[ps] = held
                    stages.append((ps, pk))
                    pk = ps
                partials[k] = pk
        for v in wrt:
            if form is None:
                dv = deriv.total(e, v)
            else:
                dv = sum((pk * through(k, v) for k, pk in partials.items()), sp.Integer(0))
            if dv == 0:
                continue
            # A partial of sqrt(u) is printed as 1/(2N) when N = sqrt(u) is a stage.
            if not e.is_Atom and form is None:
                dv = dv.subs(e, s)
            if _is_atom(dv):
                row[v] = dv
            else:
                ds = sp.Symbol(f"d{s}_d{v}")
                assert ds not in names, ds
                names[ds] = (s, v)
                stages.append((ds, dv))
                row[v] = ds
        d[s] = row
    assert stage_syms <= d.keys()
    return deriv


# ----------------------------------------------------------------------------------
# Lowering: one emitted function


@dataclass
class Assignment:
    symbol: sp.Symbol
    expr: sp.Expr
    shared: bool  # depends only on arguments that are constant over a batch


@dataclass
class Block:
    """One output array of an emitted function: entries[k] is element k, row-major."""

    name: str
    entries: tuple[sp.Expr, ...]
    rows: int
    cols: int
    unit: str
    doc: str
    numpy_dims: tuple[int, ...]

    @property
    def size(self) -> int:
        return self.rows * self.cols


@dataclass
class Program:
    """Straight-line code for one emitted function."""

    name: str
    args: list[Arg]
    assignments: list[Assignment]
    blocks: list[Block]
    ops: dict[str, int]

    @property
    def hoisted(self) -> list[Assignment]:
        return [a for a in self.assignments if a.shared]

    @property
    def per_point(self) -> list[Assignment]:
        return [a for a in self.assignments if not a.shared]

    def ops_text(self) -> str:
        return ops_text(self.ops)


def value_blocks(kernel: Kernel) -> list[Block]:
    return [
        Block(o.name, o.exprs, o.size, 1, o.unit, o.doc, o.dims) for o in kernel.outputs
    ]


def jacobian_block(kernel: Kernel, deriv: Derivation, name: str, of: str, wrt: Sequence[str], doc: str) -> Block:
    out = kernel.output(of)
    cols = kernel.wrt_symbols(wrt)
    entries = tuple(deriv.total(e, v) for e in out.exprs for v in cols)
    unit = f"{out.unit} per unit of ({', '.join(wrt)})"
    return Block(name, entries, out.size, len(cols), unit, doc, (out.size, len(cols)))


def native_blocks(kernel: Kernel) -> tuple[list[Block], Derivation]:
    """Values and the Jacobians the kernel declares: the native C/numpy function."""
    wrt = []
    for j in kernel.jacobians:
        for s in kernel.wrt_symbols(j.wrt):
            if s not in wrt:
                wrt.append(s)
    deriv = derive(kernel, wrt)
    blocks = value_blocks(kernel)
    for j in kernel.jacobians:
        blocks.append(jacobian_block(kernel, deriv, j.name, j.of, j.wrt, j.doc))
    return blocks, deriv


def full_jacobian_blocks(kernel: Kernel) -> list[Block]:
    """d(every output)/d(every arg), CasADi's ``jac_`` order: output-major, then arg."""
    deriv = derive(kernel, [s for a in kernel.args for s in a.symbols])
    return [
        jacobian_block(kernel, deriv, f"jac_{o.name}_{a.name}", o.name, (a.name,),
                       f"d{o.name}/d{a.name}")
        for o in kernel.outputs
        for a in kernel.args
    ]


def lower(kernel: Kernel, name: str, blocks: list[Block], stages: list[tuple[sp.Symbol, sp.Expr]]) -> Program:
    """CSE over stages and outputs, dead-code removal, ordering, and the shared/per-point split."""
    stage_syms = [s for s, _ in stages]
    flat = [e for b in blocks for e in b.entries]
    rhs = [e for _, e in stages] + flat
    temps = sp.numbered_symbols("t", start=0)
    # Avoid clashing with any symbol already used (args or stages).
    used = {str(s) for a in kernel.args for s in a.symbols} | {str(s) for s in stage_syms}
    temps = (t for t in temps if str(t) not in used)
    replacements, reduced = sp.cse(rhs, symbols=temps, order="none")
    defs: dict[sp.Symbol, sp.Expr] = dict(replacements)
    for s, e in zip(stage_syms, reduced[: len(stage_syms)]):
        defs[s] = e
    outs = reduced[len(stage_syms):]
    # Inline definitions that are another symbol, its negative or a number (a sign change is
    # free inside a sum), and merge definitions that inlining made identical (a partial
    # equal to a value stage, as du1/dkappa = u2 of a rotation): each such pass can expose
    # more, so repeat to a fixed point.
    rank0 = {s: i for i, s in enumerate(stage_syms)}
    while True:
        alias = {s: e for s, e in defs.items() if _is_atom(e)}
        first: dict[sp.Expr, sp.Symbol] = {}
        for s in sorted(defs, key=lambda z: (rank0.get(z, len(rank0)), _temp_index(z), str(z))):
            if s in alias:
                continue
            if defs[s] in first:
                alias[s] = first[defs[s]]
            else:
                first[defs[s]] = s
        if not alias:
            break
        for s in list(alias):
            e = alias[s]
            while True:
                e2 = e.xreplace(alias)
                if e2 == e:
                    break
                e = e2
            alias[s] = e
            del defs[s]
        defs = {s: e.xreplace(alias) for s, e in defs.items()}
        outs = [o.xreplace(alias) for o in outs]

    # Emit in stage order, each after its dependencies (depth first), dropping dead code.
    order: list[sp.Symbol] = []
    seen: set[sp.Symbol] = set()

    def visit(sym: sp.Symbol) -> None:
        if sym in seen or sym not in defs:
            return
        seen.add(sym)
        for dep in sorted(defs[sym].free_symbols, key=lambda z: str(z)):
            visit(dep)
        order.append(sym)

    needed: set[sp.Symbol] = set()
    stack = [s for o in outs for s in o.free_symbols]
    while stack:
        s = stack.pop()
        if s in needed or s not in defs:
            continue
        needed.add(s)
        stack.extend(defs[s].free_symbols)
    rank = {s: i for i, s in enumerate(stage_syms)}
    for s in sorted(needed, key=lambda z: (rank.get(z, len(rank)), _temp_index(z))):
        visit(s)

    per_point_args = {s for a in kernel.args if a.per_point for s in a.symbols}
    point_dep: set[sp.Symbol] = set()
    assignments = []
    for s in order:
        shared = not (defs[s].free_symbols & (per_point_args | point_dep))
        if not shared:
            point_dep.add(s)
        assignments.append(Assignment(s, defs[s], shared))

    it = iter(outs)
    new_blocks = [
        Block(b.name, tuple(next(it) for _ in b.entries), b.rows, b.cols, b.unit, b.doc, b.numpy_dims)
        for b in blocks
    ]
    ops = count_ops([a.expr for a in assignments] + list(outs))
    return Program(name, kernel.args, assignments, new_blocks, ops)


def hoist_shared(program: Program) -> Program:
    """The batch form of a program: the parts of per-point sums and products that depend
    on shared inputs alone (the -f a3 of X1 = a1 x + a2 y - f a3) become shared
    assignments, computed once per batch instead of once per point.

    Only the grouping of terms changes (a sum's shared terms are added first), so the
    batch results may differ from the single-point function's in the last bits.
    """
    per_point_args = {s for a in program.args if a.per_point for s in a.symbols}
    point_dep = per_point_args | {a.symbol for a in program.assignments if not a.shared}
    taken = {str(s) for a in program.args for s in a.symbols} | {str(a.symbol) for a in program.assignments}
    names = (sp.Symbol(f"h{k}") for k in range(10**6) if f"h{k}" not in taken)
    made: dict[sp.Expr, sp.Symbol] = {}
    new: list[Assignment] = []

    def shared(e: sp.Expr) -> bool:
        return not (e.free_symbols & point_dep)

    def split(e: sp.Expr) -> sp.Expr:
        if e.is_Atom or shared(e):
            return e
        args = [split(a) for a in e.args]
        if e.is_Add or e.is_Mul:
            sh = [a for a in args if shared(a) and not a.is_Number]
            if len(sh) >= 2 or (sh and not _is_atom(sh[0])):
                part = e.func(*sh)
                if part not in made:
                    made[part] = next(names)
                    new.append(Assignment(made[part], part, True))
                return e.func(made[part], *[a for a in args if not (shared(a) and not a.is_Number)])
        return e.func(*args)

    assignments = [a if a.shared else Assignment(a.symbol, split(a.expr), False) for a in program.assignments]
    blocks = [Block(b.name, tuple(split(e) for e in b.entries), b.rows, b.cols, b.unit, b.doc, b.numpy_dims)
              for b in program.blocks]
    shared_part = [a for a in assignments if a.shared] + new
    assignments = shared_part + [a for a in assignments if not a.shared]
    ops = count_ops([a.expr for a in assignments] + [e for b in blocks for e in b.entries])
    return Program(program.name, program.args, assignments, blocks, ops)


def _temp_index(s: sp.Symbol) -> int:
    n = str(s)
    return int(n[1:]) if n[:1] == "t" and n[1:].isdigit() else -1


# ----------------------------------------------------------------------------------
# Operation counts, in the terms the C printer emits


OP_KINDS = ("add", "mul", "div", "sqrt", "trig", "other")


def count_ops(exprs: Sequence[sp.Expr]) -> dict[str, int]:
    """Floating-point operations of the emitted expressions, as the C printer prints them.

    The rules follow templates/printers.py (integer and half-integer powers up to 8 as
    products, one division and one square root) and SymPy's C printing of products
    (factors with a negative power go to one denominator: x*y**-1 prints as x/y,
    x*y**-1*z**-2 as x/(y*(z*z))):

    * an n-ary sum: n-1 additions (a subtraction counts as an addition);
    * a product: with p factors of non-negative power (a factor -1 is a sign change, not
      a factor; a rational coefficient is one constant) and q factors of negative power,
      max(p - 1, 0) multiplications, and for q > 0 one division plus q - 1
      multiplications forming the denominator;
    * a power x**k, or a denominator factor x**-k, with |k| an integer: |k| - 1
      multiplications; with |k| = m + 1/2: one square root and m multiplications;
      a standalone negative power (1.0/x) is one division more;
    * any other power (printed with pow): ``other``;
    * sin, cos and the inverse functions: ``trig``.

    The counts match the operators of the printed C: tests/test_generated.py counts
    them in the emitted code of every kernel.
    """
    c = dict.fromkeys(OP_KINDS, 0)

    def printed_as_products(p: sp.Expr) -> bool:
        return bool(p.is_Rational and p.q in (1, 2) and abs(p) <= 8)

    def power(p: sp.Expr) -> None:
        """The operations of b**p, p > 0, b excluded."""
        if not printed_as_products(p):
            c["other"] += 1
        elif p.q == 1:
            c["mul"] += int(p) - 1
        else:
            c["sqrt"] += 1
            c["mul"] += int(p.p) // 2

    def walk(e: sp.Expr) -> None:
        if e.is_Atom:
            return
        if e.is_Add:
            c["add"] += len(e.args) - 1
            for a in e.args:
                walk(a)
        elif e.is_Mul:
            factors = [a for a in e.args if a != -1]
            den = [a for a in factors if a.is_Pow and a.exp.is_Rational and a.exp.is_negative]
            num = [a for a in factors if not (a.is_Pow and a.exp.is_Rational and a.exp.is_negative)]
            c["mul"] += max(len(num) - 1, 0)
            if den:
                c["div"] += 1
                c["mul"] += len(den) - 1
            for a in num:
                walk(a)
            for a in den:
                power(-a.exp)
                walk(a.base)
        elif e.is_Pow:
            b, p = e.args
            if p.is_negative and printed_as_products(p):
                c["div"] += 1
                power(-p)
            else:
                power(p)
            walk(b)
        else:
            if isinstance(e, (sp.sin, sp.cos, sp.tan, sp.asin, sp.acos, sp.atan, sp.atan2)):
                c["trig"] += 1
            else:
                c["other"] += 1
            for a in e.args:
                walk(a)

    for e in exprs:
        walk(e)
    return c


def ops_text(ops: dict[str, int]) -> str:
    names = {"add": "add/sub", "mul": "mul", "div": "div", "sqrt": "sqrt", "trig": "sin/cos/atan",
             "other": "other"}
    parts = [f"{ops[k]} {names[k]}" for k in OP_KINDS if ops.get(k)]
    return ", ".join(parts) if parts else "0"

