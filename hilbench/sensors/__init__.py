"""Sensors layer: encoder, potentiometer, motor drive and trigger between bench and MCU."""

from hilbench.sensors.signals import Encoder, MotorDrive, Potentiometer, SensorSuite, Trigger

__all__ = ["Encoder", "MotorDrive", "Potentiometer", "SensorSuite", "Trigger"]
