"""Tests of behaviors.executive."""
