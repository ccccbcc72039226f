"""Tests of behaviors.lab."""
