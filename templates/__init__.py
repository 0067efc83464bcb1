"""Jinja2 templates and printers that turn derive/'s kernels into generated/.

One folder per backend (c/, python/, docs/); ``python -m phototri.templates.render``
writes or checks the whole generated/ tree.
"""
