"""From derive/'s kernels to what the templates lay out: programs, names and lines.

For each kernel three programs are lowered (see derive/ir.py):

* ``native``: the values and the Jacobians the kernel declares (``phototri_<name>``,
  ``phototri_<name>_batch`` in C; ``<name>`` in numpy);
* ``values``: the values alone (the CasADi external entry ``phototri_<name>_casadi``);
* ``jacobian``: every value output w.r.t. every argument (``jac_phototri_<name>_casadi``
  in C, ``<name>_jacobians`` in numpy), with its sparsity.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..derive import ir
from .printers import C_RESERVED, PY_RESERVED, CPrinter, PyPrinter, local_names

PREFIX = "phototri_"


@dataclass
class Lowered:
    kernel: ir.Kernel
    module: str
    native: ir.Program
    values: ir.Program
    jacobian: ir.Program
    derivation: ir.Derivation

    @property
    def name(self) -> str:
        return self.kernel.name

    @property
    def c_name(self) -> str:
        return PREFIX + self.kernel.name


def lower_kernel(kernel: ir.Kernel, module: str) -> Lowered:
    blocks, deriv = ir.native_blocks(kernel)
    native = ir.lower(kernel, kernel.name, blocks, deriv.stages)
    values = ir.lower(kernel, kernel.name + "_values", ir.value_blocks(kernel), kernel.written_stages())
    full = ir.derive(kernel, [s for a in kernel.args for s in a.symbols])
    jac = ir.lower(kernel, kernel.name + "_jacobians", ir.full_jacobian_blocks(kernel), full.stages)
    return Lowered(kernel, module, native, values, jac, deriv)


def _used(program: ir.Program) -> set[sp.Symbol]:
    used: set[sp.Symbol] = set()
    for a in program.assignments:
        used |= a.expr.free_symbols
    for b in program.blocks:
        for e in b.entries:
            used |= e.free_symbols
    return used


# ----------------------------------------------------------------------------------
# C


@dataclass
class Roots:
    """The batch loop in chunks of points, where the per-point work takes square roots:
    one pass forms the roots' arguments, one takes the roots, one does the rest. The path
    of a compiler without GCC's vector extension (see Vectors), where the target has SSE2
    or AVX.

    gcc keeps sqrt's errno path (a library call for a negative argument) in a loop unless
    -fno-math-errno is given, for the whole translation unit only, and a loop with the
    call is not vectorised. The root pass keeps the calls in a loop of its own, so the
    two others vectorise; the first pass repeats the work the arguments need (the rays
    and their cross products) rather than storing it. Every value is the same expression
    as in the plain loop, so the results are bit-identical.
    """

    arrays: list[str]       # one chunk array per root
    arg_loads: list[str]    # pass 1: the per-point loads and assignments the arguments need
    arg_work: list[str]
    arg_stores: list[str]   # "<array>[j] = <argument>;"
    point_loads: list[str]  # pass 3
    root_loads: list[str]   # "const double <root> = <array>[j];"
    per_point: list[str]
    stores: list[str]


@dataclass
class Vectors:
    """The batch loop two points at a time, on GCC's and Clang's vector type of two doubles
    (``phototri_v2d``, templates/c/family.c.jinja): the per-point expressions printed as
    they are, on vectors (a shared scalar meets a vector lane by lane), the square roots
    by ``phototri_sqrt2``; each output block's entries of the two points, which are
    adjacent in memory, stored two doubles at a time (``phototri_store2``). Every lane is
    the plain loop's expression, evaluated in the same order: bit-identical results, with
    no cost model to satisfy (gcc -O2 vectorises a loop only when it needs no epilogue or
    runtime checks) and no pass of its own for the roots.
    """

    point_loads: list[str]  # "const phototri_v2d <sym> = {<a>[<size>*i + <j>], <a>[<size>*i + <size + j>]};"
    per_point: list[str]    # the assignments, each root before the first line that takes it
    stores: list[str]       # per block: "const phototri_v2d <o> = <entry>;", then its stores
    prefetches: list[str]   # the output records PHOTOTRI_AHEAD points on, a cache line apart
    roots: bool             # takes square roots (phototri_sqrt2)


@dataclass
class CBody:
    shared_loads: list[str]
    point_loads: list[str]
    hoisted: list[str]
    per_point: list[str]
    stores: list[str]
    roots: Roots | None = None
    sincos: bool = False  # calls phototri_sincos (the family's file must define it)
    vectors: Vectors | None = None
    # the single-point function's stores two doubles at a time (phototri_store2), for the
    # GCC/Clang build; `stores` stays the plain C99 one. None where no block has two entries.
    paired_stores: list[str] | None = None


def _fresh(stem: str, taken: set, count: int | None = None) -> str:
    """stem, with underscores added until neither it (count None) nor any of stem0 ..
    stem<count - 1> is a name already taken: the names the batch loops add for themselves."""
    while ({stem} if count is None else {f"{stem}{k}" for k in range(count)}) & taken:
        stem += "_"
    return stem


def _trig_args(exprs) -> list[sp.Expr]:
    """Arguments of the sines and cosines in exprs, in order of appearance."""
    out: list[sp.Expr] = []
    for e in exprs:
        for node in sp.preorder_traversal(e):
            if isinstance(node, (sp.sin, sp.cos)) and node.args[0] not in out:
                out.append(node.args[0])
    return out


def _sincos_lines(seq, stores, point_exprs, inputs: set, names: dict) -> tuple[int, list[str], dict] | None:
    """Where and how the sines and cosines of a body are taken by phototri_sincos.

    ``seq``: the assignments in the order they are printed; ``stores``: the output
    expressions after them; ``point_exprs``: work in a batch loop, where no angle may be
    (the calls are made once, before it). Returns (index in seq to insert at, the lines,
    {argument: (sines' array, cosines' array, index)}), or None when the body keeps libm's
    calls: no angle, an angle that is per point, or an argument not yet defined where its
    first use is.
    """
    if _trig_args(point_exprs):
        return None
    args = _trig_args([a.expr for a in seq] + list(stores))
    if not args or any(_trig_args([x]) for x in args):
        return None
    first = next((i for i, a in enumerate(seq) if _trig_args([a.expr])), len(seq))
    known = set(inputs) | {a.symbol for a in seq[:first]}
    if any(not x.free_symbols <= known for x in args):
        return None
    taken = set(names.values())
    s_name, c_name = _fresh("sincos_s", taken), _fresh("sincos_c", taken)
    pr = CPrinter(names)
    lines = ["#if defined(PHOTOTRI_OWN_TRIG)", f"double {s_name}[{len(args)}], {c_name}[{len(args)}];"]
    lines += [f"phototri_sincos({pr.doprint(x)}, &{s_name}[{k}], &{c_name}[{k}]);" for k, x in enumerate(args)]
    lines.append("#endif")
    return first, lines, {x: (s_name, c_name, k) for k, x in enumerate(args)}


def _root_bases(exprs) -> list[sp.Expr]:
    """Bases of the square roots the C printer emits (half-integer powers up to 8), in order."""
    out: list[sp.Expr] = []
    for e in exprs:
        for node in sp.preorder_traversal(e):
            if node.is_Pow and node.exp.is_Rational and node.exp.q == 2 and abs(node.exp) <= 8:
                if node.base not in out:
                    out.append(node.base)
    return out


def _roots(program: ir.Program, names: dict, point_syms: set, load_line: dict, stores_of) -> Roots | None:
    per_point = [a for a in program.assignments if not a.shared]
    point_dep = set(point_syms) | {a.symbol for a in per_point}
    exprs = [a.expr for a in per_point] + [e for b in program.blocks for e in b.entries]
    bases = [b for b in _root_bases(exprs) if b.free_symbols & point_dep]
    if not bases or any(_root_bases([b]) for b in bases):
        return None  # no roots, or roots of roots: the plain loop
    defs = {a.symbol: a for a in per_point}
    need: set = set()
    stack = [s for b in bases for s in b.free_symbols]
    while stack:
        x = stack.pop()
        if x in need:
            continue
        need.add(x)
        if x in defs:
            stack.extend(defs[x].expr.free_symbols)
    if _root_bases([defs[x].expr for x in need if x in defs]):
        return None
    taken = set(names.values())
    stem = _fresh("root", taken, len(bases))
    arrays = [f"{stem}{k}" for k in range(len(bases))]
    roots = {b: f"{arr}_j" for b, arr in zip(bases, arrays)}
    plain = CPrinter(names)
    pr = CPrinter(names, roots)
    return Roots(
        arrays=arrays,
        arg_loads=[load_line[x] for x in load_line if x in need],
        arg_work=[f"const double {names[a.symbol]} = {plain.doprint(a.expr)};" for a in per_point if a.symbol in need],
        arg_stores=[f"{arr}[j] = {plain.doprint(b)};" for b, arr in zip(bases, arrays)],
        point_loads=list(load_line.values()),
        root_loads=[f"const double {roots[b]} = {arr}[j];" for b, arr in zip(bases, arrays)],
        per_point=[f"const double {names[a.symbol]} = {pr.doprint(a.expr)};" for a in per_point],
        stores=stores_of(pr),
    )


def _vector_printable(e: sp.Expr) -> bool:
    """Arithmetic alone: what the C printer prints with + - * / and square roots."""
    if e.atoms(sp.Function):
        return False
    return all(p.exp.is_Rational and p.exp.q in (1, 2) and abs(p.exp) <= 8 for p in e.atoms(sp.Pow))


def _vectors(program: ir.Program, names: dict, used: set) -> Vectors | None:
    if not any(a.per_point for a in program.args):
        return None
    per_point = [a for a in program.assignments if not a.shared]
    exprs = [a.expr for a in per_point] + [e for b in program.blocks for e in b.entries]
    if not all(_vector_printable(sp.sympify(e)) for e in exprs):
        return None  # a function call (sin, atan2, ...): the plain loop
    vec = {s for a in program.args if a.per_point for s in a.symbols}
    for a in per_point:
        if a.expr.free_symbols & vec:
            vec.add(a.symbol)
    bases = [b for b in _root_bases(exprs) if b.free_symbols & vec]
    if any(_root_bases([b]) for b in bases):
        return None  # roots of roots
    taken = set(names.values())
    n_out = sum(len(b.entries) for b in program.blocks)
    root_stem, out_stem = _fresh("root", taken, len(bases)), _fresh("o", taken, n_out)
    roots = {b: f"{root_stem}{k}" for k, b in enumerate(bases)}
    pr = CPrinter(names, roots)
    lines: list[str] = []
    done: set = set()

    def roots_of(e):
        for b in _root_bases([e]):
            if b in roots and b not in done:
                done.add(b)
                lines.append(f"const phototri_v2d {roots[b]} = phototri_sqrt2({pr.doprint(b)});")

    loads = []
    for a in program.args:
        if a.per_point:
            for j, s in enumerate(a.symbols):
                if s in used:
                    loads.append(f"const phototri_v2d {names[s]} = "
                                 f"{{{a.name}[{a.size}*i + {j}], {a.name}[{a.size}*i + {a.size + j}]}};")
    for a in per_point:
        roots_of(a.expr)
        kind = "phototri_v2d" if a.symbol in vec else "double"
        lines.append(f"const {kind} {names[a.symbol]} = {pr.doprint(a.expr)};")
    per_point_lines, lines = lines, []
    k = 0
    for b in program.blocks:
        lanes = [[], []]  # the block's doubles of the first point, then of the second
        for e in b.entries:
            e = sp.sympify(e)
            roots_of(e)
            if e.free_symbols & vec:
                lines.append(f"const phototri_v2d {out_stem}{k} = {pr.doprint(e)};")
                lanes[0].append(f"{out_stem}{k}[0]")
                lanes[1].append(f"{out_stem}{k}[1]")
                k += 1
            else:
                lanes[0].append(pr.doprint(e))
                lanes[1].append(pr.doprint(e))
        seq = lanes[0] + lanes[1]
        lines += [f"phototri_store2({b.name} + {b.size}*i + {q}, {seq[q]}, {seq[q + 1]});"
                  for q in range(0, len(seq), 2)]
    prefetches = [f"__builtin_prefetch({b.name} + {b.size}*(i + PHOTOTRI_AHEAD){f' + {q}' if q else ''}, 1);"
                  for b in program.blocks for q in range(0, 2 * b.size, 8)]
    return Vectors(point_loads=loads, per_point=per_point_lines, stores=lines, prefetches=prefetches,
                   roots=bool(roots))


def c_body(program: ir.Program, *, batch: bool, casadi: str | None = None) -> CBody:
    """Lines of a C function body.

    ``casadi``: None for the native API (outputs are the block names, dense, row-major);
    "values" or "jacobian" for CasADi's external ABI (inputs ``arg[k]`` may be NULL and
    read as zeros, outputs ``res[k]`` may be NULL and are skipped; Jacobian blocks
    stored as their compressed-column nonzeros).
    """
    params = [a.name for a in program.args] + [b.name for b in program.blocks]
    syms = [s for a in program.args for s in a.symbols] + [a.symbol for a in program.assignments]
    names = local_names(syms, params, C_RESERVED)
    used = _used(program)
    inputs = {s for a in program.args for s in a.symbols}
    shared_seq = [a for a in program.assignments if a.shared]
    point_seq = [a for a in program.assignments if not a.shared]
    all_stores = [e for b in program.blocks for e in b.entries]
    if batch:
        plan = _sincos_lines(shared_seq, [], [a.expr for a in point_seq] + all_stores, inputs, names)
    else:
        plan = _sincos_lines(shared_seq + point_seq, all_stores, [], inputs, names)
    pr = CPrinter(names, trig=plan[2] if plan else None)
    shared_loads, point_loads = [], []
    for k, a in enumerate(program.args):
        for j, s in enumerate(a.symbols):
            if s not in used:
                continue
            if casadi:
                src = f"arg[{k}] ? arg[{k}][{j}] : 0.0"
            elif batch and a.per_point:
                src = f"{a.name}[{a.size}*i + {j}]"
            else:
                src = f"{a.name}[{j}]"
            (point_loads if (batch and a.per_point) else shared_loads).append(
                f"const double {names[s]} = {src};")
    hoisted = [f"const double {names[a.symbol]} = {pr.doprint(a.expr)};" for a in shared_seq]
    per_point = [f"const double {names[a.symbol]} = {pr.doprint(a.expr)};" for a in point_seq]
    if not batch:
        per_point = hoisted + per_point
        hoisted = []
    if plan:
        at, lines, _ = plan
        target = hoisted if batch else per_point
        target[at:at] = lines
    stores = []
    if casadi is None:
        def stores_of(printer):
            return [f"{b.name}[{f'{b.size}*i + ' if batch else ''}{j}] = {printer.doprint(e)};"
                    for b in program.blocks for j, e in enumerate(b.entries)]
        stores = stores_of(pr)
        roots = None
        if batch:
            load_line = {}
            for a in program.args:
                if a.per_point:
                    for j, s in enumerate(a.symbols):
                        if s in used:
                            load_line[s] = f"const double {names[s]} = {a.name}[{a.size}*i + {j}];"
            roots = _roots(program, names, {s for a in program.args if a.per_point for s in a.symbols},
                           load_line, stores_of)
            return CBody(shared_loads, point_loads, hoisted, per_point, stores, roots, bool(plan),
                         _vectors(program, names, used))
        return CBody(shared_loads, point_loads, hoisted, per_point, stores, roots, bool(plan),
                     paired_stores=_paired_stores(program, pr))
    for k, b in enumerate(program.blocks):
        entries = b.entries if casadi == "values" else [b.entries[idx] for idx in ccs_order(b)]
        if not entries:
            continue
        stores.append(f"if (res[{k}]) {{")
        stores += [f"  res[{k}][{j}] = {pr.doprint(e)};" for j, e in enumerate(entries)]
        stores.append("}")
    return CBody(shared_loads, point_loads, hoisted, per_point, stores, sincos=bool(plan))


def _paired_stores(program: ir.Program, pr) -> list[str] | None:
    """Each block's entries two at a time (the last of an odd block alone): half the store
    instructions of one per entry. Where the outputs stream to memory that is not in cache
    (a caller's array of records), the stores wait for their cache lines in the store
    buffer, and a pair takes one of its slots, not two (bench/kernels_c.py, function 3 at
    -O2 streaming: 0.77 and 0.79 of the best peer against 0.84 and 0.86 with one store an
    entry, two alternating runs; docs/benchmarks.md, round 9)."""
    if all(len(b.entries) < 2 for b in program.blocks):
        return None
    lines = []
    for b in program.blocks:
        vals = [pr.doprint(e) for e in b.entries]
        lines += [f"phototri_store2({b.name}{f' + {q}' if q else ''}, {vals[q]}, {vals[q + 1]});"
                  for q in range(0, len(vals) - 1, 2)]
        if len(vals) % 2:
            lines.append(f"{b.name}[{len(vals) - 1}] = {vals[-1]};")
    return lines


def ccs_order(block: ir.Block) -> list[int]:
    """Row-major indices of the structural nonzeros, in compressed-column order."""
    return [i * block.cols + j for j in range(block.cols) for i in range(block.rows)
            if block.entries[i * block.cols + j] != 0]


def ccs_sparsity(rows: int, cols: int, nonzero) -> list[int]:
    """CasADi's sparsity table [nrow, ncol, colind[ncol+1], row[nnz]]."""
    colind, row = [0], []
    for j in range(cols):
        for i in range(rows):
            if nonzero(i, j):
                row.append(i)
        colind.append(len(row))
    return [rows, cols] + colind + row


def casadi_tables(low: Lowered) -> dict:
    """Names and sparsity tables of the two external entry points."""
    k = low.kernel
    args = [(a.name, ccs_sparsity(a.size, 1, lambda i, j: True)) for a in k.args]
    outs = [(o.name, ccs_sparsity(o.size, 1, lambda i, j: True)) for o in k.outputs]
    nominal = [(f"out_{o.name}", ccs_sparsity(o.size, 1, lambda i, j: False)) for o in k.outputs]
    jac_outs = [
        (b.name, ccs_sparsity(b.rows, b.cols, lambda i, j, b=b: b.entries[i * b.cols + j] != 0))
        for b in low.jacobian.blocks
    ]
    return {"values": {"in": args, "out": outs}, "jacobian": {"in": args + nominal, "out": jac_outs}}


# ----------------------------------------------------------------------------------
# numpy


@dataclass
class PyBody:
    """Lines of a numpy function body.

    A batched program (one with per-point arguments) is laid out for a loop over chunks
    of points (``for s in chunks``): the shared loads and the hoisted assignments come
    before the loop, the per-point loads, assignments and the stores inside it, indexed
    by the chunk's slice ``s``. Otherwise everything is straight-line code over ``...``.
    """

    batch: bool
    shared_loads: list[str]
    point_loads: list[str]
    hoisted: list[str]
    per_point: list[str]
    blocks: list[dict]


def _py_index(lead: str, dims: tuple[int, ...], j: int) -> str:
    if dims == ():
        return lead
    if len(dims) == 1:
        return f"{lead}, {j}"
    return f"{lead}, {j // dims[1]}, {j % dims[1]}"


def py_body(program: ir.Program) -> PyBody:
    params = [a.name for a in program.args]
    syms = [s for a in program.args for s in a.symbols] + [a.symbol for a in program.assignments]
    names = local_names(syms, [p for p in params], PY_RESERVED)
    # A scalar group's only symbol may share the group's name: the argument is its value.
    pr = PyPrinter(names)
    used = _used(program)
    batch = any(a.per_point for a in program.args)
    shared_loads, point_loads = [], []
    for a in program.args:
        point = batch and a.per_point
        for j, s in enumerate(a.symbols):
            if s not in used:
                continue
            if a.dims == () and not point:
                src = a.name
            else:
                src = f"{a.name}[{_py_index('s' if point else '...', a.dims, j)}]"
            (point_loads if point else shared_loads).append(f"{names[s]} = {src}")
    hoisted = [f"{names[a.symbol]} = {pr.doprint(a.expr)}" for a in program.assignments if a.shared or not batch]
    per_point = [f"{names[a.symbol]} = {pr.doprint(a.expr)}" for a in program.assignments
                 if batch and not a.shared]
    blocks = []
    for b in program.blocks:
        stores = [f"{b.name}[{_py_index('s' if batch else '...', b.numpy_dims, j)}] = {pr.doprint(e)}"
                  for j, e in enumerate(b.entries) if e != 0]
        blocks.append({"name": b.name, "dims": b.numpy_dims, "stores": stores, "doc": b.doc,
                       "unit": b.unit, "rows": b.rows, "cols": b.cols,
                       "dense": all(e != 0 for e in b.entries)})
    return PyBody(batch, shared_loads, point_loads, hoisted, per_point, blocks)


# ----------------------------------------------------------------------------------
# Documents


def latex_names(low: Lowered) -> dict[sp.Symbol, str]:
    k = low.kernel
    names = dict(k.latex)
    for s in [s for a in k.args for s in a.symbols] + [s for s, _ in k.stages]:
        names.setdefault(s, sp.latex(s))
    for ds, (s, v) in low.derivation.derivative_symbols.items():
        names[ds] = rf"\frac{{\partial {names.get(s, sp.latex(s))}}}{{\partial {names.get(v, sp.latex(v))}}}"
        if ds in low.derivation.held:
            fixed = ", ".join(names.get(h, sp.latex(h)) for h in low.derivation.held[ds])
            names[ds] = rf"\left.{names[ds]}\right|_{{{fixed}}}"
    return names


def doc_view(low: Lowered) -> dict:
    k = low.kernel
    names = latex_names(low)

    def tex(e):
        return sp.latex(e, symbol_names=names)

    # a stage that only renames another (a copy a Form is attached to) says nothing
    value_stages = [(tex(s), tex(e)) for s, e in k.stages if not (e.is_Symbol and tex(e) == tex(s))]
    value_set = {s for s, _ in k.stages}
    # A stage with a Form (derive/ir.py) is listed again among the partials, as evaluated.
    defined = dict(k.stages)
    partials = [(tex(s), tex(e)) for s, e in low.derivation.stages
                if s not in value_set or e != defined[s]]
    outputs = []
    for o in k.outputs:
        outputs.append({"name": o.name, "unit": o.unit, "doc": o.doc,
                        "entries": [tex(e) for e in o.exprs]})
    jacobians = []
    for j in k.jacobians:
        o = k.output(j.of)
        cols = k.wrt_symbols(j.wrt)
        rows = []
        for i, e in enumerate(o.exprs):
            for v in cols:
                d = low.derivation.total(e, v)
                if d != 0:
                    rows.append((rf"\frac{{\partial {o.name}_{{{i + 1}}}}}{{\partial {names.get(v, tex(v))}}}", tex(d)))
        jacobians.append({"name": j.name, "doc": j.doc, "rows": o.size, "cols": len(cols),
                          "columns": [names.get(v, tex(v)) for v in cols], "entries": rows})
    return {"value_stages": value_stages, "partials": partials, "outputs": outputs,
            "jacobians": jacobians, "forms": bool(k.forms), "args": [(a, [names.get(s, tex(s)) for s in a.symbols]) for a in k.args]}
