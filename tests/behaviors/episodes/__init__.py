"""Tests of behaviors.episodes."""
