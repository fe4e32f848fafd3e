import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))  # report_helpers.py (importlib mode does not add test folders)
