"""The adjustment methods, one module each, and the result type they all return."""
