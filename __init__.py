"""phototri: rigorous aerial triangulation from independent stereo models.

The repository root is this package (see pyproject.toml):

* ``phototri.derive``    -- SymPy derivations of every kernel;
* ``phototri.templates`` -- printers and Jinja2 templates that emit them;
* ``phototri.generated`` -- the emitted numpy kernels (and, as data, the C kernels and
  the derivation documents);
* ``phototri.runtime``   -- the CasADi runtime and the command line.

Data flows one way: derive -> templates -> generated -> runtime.
"""

__version__ = "0.1.0"
