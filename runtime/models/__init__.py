"""From image coordinates to models: relative orientation, model formation (eqs 13-15),
starting values of the block, and every photo's exterior orientation from its models."""
