"""Pictures of the plants (no session reads this package: editing it reruns no session)."""
