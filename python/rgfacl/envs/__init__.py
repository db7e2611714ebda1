"""Environments over the Rust game: :class:`PursuitEvasionEnv` (Gymnasium, registered as
``rgfacl/PursuitEvasion-v0``), :class:`PursuitEvasionVectorEnv` (its native Gymnasium vector
environment, what ``gymnasium.make_vec`` returns for it) and :class:`PursuitEvasionParallelEnv`
(PettingZoo, game 3; needs ``pettingzoo``, imported on first use); the suite's
:class:`HomicidalChauffeurEnv` and :class:`GuardingTerritoryEnv` (``docs/suite.md``) with their
native vector environments :class:`HomicidalChauffeurVectorEnv` and
:class:`GuardingTerritoryVectorEnv` and PettingZoo versions."""

from __future__ import annotations

from typing import Any

__all__ = [
    "GuardingTerritoryEnv",
    "GuardingTerritoryParallelEnv",
    "GuardingTerritoryVectorEnv",
    "HomicidalChauffeurEnv",
    "HomicidalChauffeurParallelEnv",
    "HomicidalChauffeurVectorEnv",
    "PursuitEvasionEnv",
    "PursuitEvasionParallelEnv",
    "PursuitEvasionVectorEnv",
]


def __getattr__(name: str) -> Any:
    # Lazy, so that `import rgfacl.envs` needs neither gymnasium nor pettingzoo until used;
    # each class is kept in the module's namespace once imported.
    value = _load(name)
    globals()[name] = value
    return value


def _load(name: str) -> Any:
    if name in ("HomicidalChauffeurParallelEnv", "GuardingTerritoryParallelEnv"):
        try:
            from rgfacl.envs import suite_parallel
        except ImportError as e:
            raise ImportError(f"{name} needs pettingzoo: pip install 'rgfacl[pettingzoo]'") from e
        return getattr(suite_parallel, name)
    if name in ("HomicidalChauffeurVectorEnv", "GuardingTerritoryVectorEnv"):
        from rgfacl.envs import suite_vector

        return getattr(suite_vector, name)
    if name == "GuardingTerritoryEnv":
        from rgfacl.envs.territory import GuardingTerritoryEnv

        return GuardingTerritoryEnv
    if name == "HomicidalChauffeurEnv":
        from rgfacl.envs.chauffeur import HomicidalChauffeurEnv

        return HomicidalChauffeurEnv
    if name == "PursuitEvasionEnv":
        from rgfacl.envs.pursuit_evasion import PursuitEvasionEnv

        return PursuitEvasionEnv
    if name == "PursuitEvasionVectorEnv":
        from rgfacl.envs.vector import PursuitEvasionVectorEnv

        return PursuitEvasionVectorEnv
    if name == "PursuitEvasionParallelEnv":
        try:
            from rgfacl.envs.parallel import PursuitEvasionParallelEnv
        except ImportError as e:
            raise ImportError(
                "PursuitEvasionParallelEnv needs pettingzoo: pip install 'rgfacl[pettingzoo]'"
            ) from e
        return PursuitEvasionParallelEnv
    raise AttributeError(f"module 'rgfacl.envs' has no attribute {name!r}")
