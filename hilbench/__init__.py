"""hilbench: a hardware-in-the-loop bench for the embedded MPC lab (cart-pendulum + DC motor)."""

__version__ = "0.1.0"
