"""pendulum.lab: from the paper's LQR to a lab rig (notebook 10).

A rig drives the cart with a DC motor (voltage in, back-EMF), reads encoders
(counts, no velocities) and runs its controller at a sample time, one sample
late. This package models that (:mod:`pendulum.lab.rig`), designs the digital
LQR with a Kalman filter on the counts (:mod:`pendulum.lab.design`), runs it in
the sampled loop on the nonlinear model (:mod:`pendulum.lab.loop`) and writes it
as C99 for a microcontroller (:mod:`pendulum.lab.export`). It sits at the
analysis layer: it imports the model and simulation, nothing above.
"""
from pendulum.lab.design import (DigitalController, continuous_gain, default_weights, delayed_plant, digital_lqr,
                                 discrete_plant, sampled_feedback_radius)
from pendulum.lab.export import CController, c_compiler, c_source, compile_c
from pendulum.lab.loop import (BALANCE, CatchRate, LoopResult, balanced, catch_rate, closed_loop,
                               perturbed_trials, tilted_starts, wilson_interval)
from pendulum.lab.rig import (RIG, TEACHING_RIG, Motor, Rig, counts_to_deviation, encoder_counts, upright_counts,
                              voltage_plant)

__all__ = ["Motor", "Rig", "RIG", "TEACHING_RIG", "encoder_counts", "counts_to_deviation", "upright_counts",
           "voltage_plant", "digital_lqr", "DigitalController", "continuous_gain", "default_weights",
           "discrete_plant", "delayed_plant", "sampled_feedback_radius", "c_source", "c_compiler", "compile_c",
           "CController", "closed_loop", "LoopResult", "balanced", "catch_rate", "CatchRate", "wilson_interval",
           "perturbed_trials", "tilted_starts", "BALANCE"]
