"""fqcheck: flying-qualities checks from piloted frequency sweeps.

Data flow: spec -> data -> freqresp -> loes -> criteria -> compare -> report.
"""

__version__ = "0.1.0"
