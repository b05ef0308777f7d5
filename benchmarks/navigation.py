"""Navigation (issue 16): does the robot get there?  Every ordered pair of landmarks driven, per world.

* **All pairs**: the reachable landmarks of a world ordered so that every ordered pair follows each other
  once (`sim.tours.pair_tour`, an Euler circuit), driven leg by leg on the simulated TurtleBot; a failed
  leg is counted and the robot put where the leg should have ended, so every pair is tried.  In the
  building world (over a hundred landmarks, ten thousand pairs) every ordered pair of *rooms* is driven,
  and every landmark from home and back.
* **Tours**: all reachable landmarks in random orders (seeded), as one program would visit them.
* **Random starts**: from random free poses (seeded), three landmarks each.

The legs are split over two processes (the machine's two cores); the times are simulated and wall seconds.
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

from sim.tours import Leg, drive, pair_tour, random_start, reachable_landmarks
from sim.world import Place, load_world, world_names

from .report import Table

LARGE = 40
"""A world with more landmarks than this drives all pairs of its rooms, not of everything."""


@dataclass
class Drive:
    world: str
    what: str
    legs: list[Leg]
    wall_s: float

    @property
    def ok(self) -> int:
        return sum(leg.ok for leg in self.legs)


def _drive(world: str, goals: list[str], start_seed: int | None) -> list[Leg]:
    w = load_world(world)
    start = random_start(w, random.Random(start_seed)) if start_seed is not None else None
    return drive(w, goals, start)


def _split(sequence: list[str], parts: int) -> list[list[str]]:
    """A tour cut into `parts` pieces that overlap by one landmark, so no pair is lost at a cut."""
    cut = [round(i * (len(sequence) - 1) / parts) for i in range(parts + 1)]
    return [sequence[cut[i]:cut[i + 1] + 1] for i in range(parts)]


def plans(world: str) -> list[tuple[str, list[str]]]:
    """What to drive in a world: (what, goals) pieces, each a drive of its own from the start."""
    w = load_world(world)
    names = reachable_landmarks(w)
    out: list[tuple[str, list[str]]] = []
    if len(names) <= LARGE:
        out += [("all pairs", piece) for piece in _split(pair_tour(names), 4)]
    else:
        rooms = [n for n in names if isinstance(w.find(n), Place)]
        out += [("all pairs of rooms", piece) for piece in _split(pair_tour(rooms), 8)]
        others = [n for n in names if n not in rooms]
        there_and_back = [g for n in others for g in (n, "home")]
        out += [("every landmark from home and back", piece) for piece in _split(there_and_back, 4)]
    for seed in range(6):
        order = names[:]
        random.Random(f"{world} tour {seed}").shuffle(order)
        out.append((f"tour {seed + 1} of 6", order))
    return out


def run_all(log: Callable[[str], None], worlds: list[str] | None = None, jobs: int = 2) -> list[Drive]:
    results: list[Drive] = []
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        for world in worlds or world_names():
            pieces = plans(world)
            rng = random.Random(f"{world} starts")
            starts = [(rng.randrange(10**6), rng.sample(reachable_landmarks(load_world(world)), 3))
                      for _ in range(6)]
            log(f"navigation: {world}: {sum(len(g) for _, g in pieces) + 18} legs")
            t0 = time.perf_counter()
            futures = [(what, pool.submit(_drive, world, goals, None)) for what, goals in pieces]
            futures += [("random starts", pool.submit(_drive, world, goals, seed)) for seed, goals in starts]
            merged: dict[str, list[Leg]] = {}
            for what, future in futures:
                merged.setdefault(what, []).extend(future.result())
            wall = time.perf_counter() - t0
            for what, legs in merged.items():
                results.append(Drive(world, what, legs, wall))
    return results


def table(results: list[Drive]) -> Table:
    t = Table("Navigation: legs driven that arrived", ["world", "what", "legs", "arrived", "share",
                                                       "simulated s", "first failure"], right={2, 3, 4, 5})
    tours: dict[str, list[Drive]] = {}
    for r in results:
        if r.what.startswith("tour"):
            tours.setdefault(r.world, []).append(r)
            continue
        failed = next((leg for leg in r.legs if not leg.ok), None)
        t.add(r.world, r.what, str(len(r.legs)), str(r.ok), f"{r.ok / max(1, len(r.legs)):.1%}",
              f"{sum(leg.sim_time for leg in r.legs):,.0f}",
              f"{failed.start} -> {failed.goal}: {failed.why}" if failed else "")
    for world, drives in tours.items():
        whole = sum(all(leg.ok for leg in d.legs) for d in drives)
        legs = sum(len(d.legs) for d in drives)
        ok = sum(d.ok for d in drives)
        failed = next((leg for d in drives for leg in d.legs if not leg.ok), None)
        t.add(world, f"tours in random orders: {whole} of {len(drives)} whole", str(legs), str(ok),
              f"{ok / max(1, legs):.1%}", f"{sum(leg.sim_time for d in drives for leg in d.legs):,.0f}",
              f"{failed.start} -> {failed.goal}: {failed.why}" if failed else "")
    t.note = ("Each leg is one Navigate on the simulated TurtleBot (pybullet), from where the last leg ended; "
              "a tour counts as whole when every leg of it arrived.")
    return t
