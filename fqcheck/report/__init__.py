"""Report stage: Results -> results.json, HTML (jinja2), PDF (weasyprint), plots."""
