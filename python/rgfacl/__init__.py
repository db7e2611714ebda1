"""rgfacl: residual gradient fuzzy actor-critic learning for differential games.

A Rust implementation of Awheda & Schwartz (2017) with Python bindings. The numerics live in
the Rust crates ``fuzzy-core`` (the fuzzy inference system and its learners) and ``pe-sim``
(the pursuit-evasion game); this package re-exports them from the native module
``rgfacl._core`` and adds the Gymnasium and PettingZoo environments and plots.

Names:

- :class:`Fis` -- zero-order Takagi-Sugeno FIS (Eqs. 12-17) with exact gradients.
"""

from __future__ import annotations

from rgfacl._core import Fis, __version__

__all__ = ["Fis", "__version__"]
