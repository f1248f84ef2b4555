"""Old module of the plots; they live in the topic modules of `fourail.plotting`."""

from . import __all__  # noqa: F401
from . import *  # noqa: F401,F403
