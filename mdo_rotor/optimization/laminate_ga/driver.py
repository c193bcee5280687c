"""The genetic-algorithm driver of the laminate design: OpenMDAO's ``SimpleGADriver`` with a seed
option and a record of every generation's fitness (the GA's convergence history)."""

from __future__ import annotations

import warnings

import numpy as np
import openmdao.api as om
from openmdao.drivers.genetic_algorithm_driver import GeneticAlgorithm


class _GenerationRecordingGA(GeneticAlgorithm):
    """OpenMDAO's genetic algorithm, keeping the fitness of every generation as it enters selection
    (after elitism has put the best point so far back into the population)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.generation_fitness = []

    def tournament(self, old_gen, fitness):
        self.generation_fitness.append(np.array(fitness, dtype=float))
        return super().tournament(old_gen, fitness)


class LaminateGADriver(om.SimpleGADriver):
    """``om.SimpleGADriver`` with a ``seed`` option and a record of every generation.

    SimpleGADriver draws its initial Latin hypercube from ``SimpleGADriver_seed`` (an environment
    variable read at construction) and its selection, crossover and mutation from numpy's global
    random generator. With ``seed`` set, a run seeds both from it and restores the global generator
    afterwards, so equal seeds give equal runs and callers' random streams are left alone (not
    thread-safe: the global generator is shared while a run lasts).

    After ``run``: ``generation_best`` and ``generation_mean`` hold the lowest and the mean fitness
    of each generation, ``max_gen + 1`` values (generation 0 is the initial population; elitism
    keeps the best non-increasing), and ``num_evaluations`` counts the model evaluations.
    OpenMDAO 3.45 deprecates SimpleGADriver in favour of pymooDriver (pymoo is not a dependency of
    this package); the deprecation warning is silenced here.
    """

    def __init__(self, **kwargs):
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=".*SimpleGADriver.*deprecated", category=om.OMDeprecationWarning)
            super().__init__(**kwargs)
        self.generation_best = np.zeros(0)
        self.generation_mean = np.zeros(0)
        self.num_evaluations = 0

    def _declare_options(self):
        super()._declare_options()
        self.options.declare("seed", default=None, types=int, allow_none=True, lower=0, upper=2**32 - 1,
                             desc="random seed of a run (initial population, selection, crossover, mutation)")

    def _setup_driver(self, problem):
        super()._setup_driver(problem)
        self._ga = _GenerationRecordingGA(self.objective_callback, comm=self._ga.comm, model_mpi=self._ga.model_mpi)

    def objective_callback(self, x, icase):
        self.num_evaluations += 1
        return super().objective_callback(x, icase)

    def run(self):
        self._ga.generation_fitness = []
        self.num_evaluations = 0
        seed = self.options["seed"]
        saved_state = np.random.get_state()
        try:
            if seed is not None:
                self._randomstate = seed       # the initial population's Latin hypercube
                np.random.seed(seed)           # selection, crossover and mutation
            with warnings.catch_warnings():    # pydoe 1.7 prefers its newer 'seed' argument
                warnings.filterwarnings("ignore", message=".*random_state.*", category=DeprecationWarning)
                warnings.filterwarnings("ignore", message=".*random_state.*", category=FutureWarning)
                failed = super().run()
        finally:
            if seed is not None:
                np.random.set_state(saved_state)
        fitness = np.array(self._ga.generation_fitness)
        self.generation_best = fitness.min(axis=1)
        self.generation_mean = fitness.mean(axis=1)
        return failed
