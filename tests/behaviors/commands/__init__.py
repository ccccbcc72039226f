"""Tests of behaviors.commands."""
