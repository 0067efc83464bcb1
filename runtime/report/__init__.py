"""Writing an adjustment's outputs: the CSV and JSON files, report.md and report.html,
figures and GeoJSON."""
