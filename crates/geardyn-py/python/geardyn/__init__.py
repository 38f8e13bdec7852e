"""geardyn: spur-gear pair dynamics from Python (placeholder, filled below)."""
from geardyn._geardyn import __version__
