"""The studies behind the figures: MD scenes and replicas, the stability map, energy
conservation, time-step studies, lattice-sum convergence and free surfaces."""
