"""Judging an adjustment: statistical tests, reliability and outlier tests, data snooping
and robust re-weighting, weak geometry."""
