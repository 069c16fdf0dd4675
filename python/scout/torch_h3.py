"""H3 from a PyTorch module: the batch scout hands a Python H3 is a numpy
float32 array [n, 2, 50, 50]; a torch.nn.Module wants a tensor. TorchH3 wraps
the module: torch.from_numpy (no copy), forward under torch.no_grad(), and the
output back as a numpy array of n values. scout.run_episode and the
environments wrap a torch.nn.Module given as ``model`` automatically.
"""

import numpy as np


class TorchH3:
    """Calls ``module`` on scout's state batches (float32 [n, 2, 50, 50], 0/1)."""

    def __init__(self, module):
        import torch

        self._torch = torch
        self.module = module.eval()

    def __call__(self, batch: np.ndarray) -> np.ndarray:
        with self._torch.no_grad():
            out = self.module(self._torch.from_numpy(batch))
        return out.reshape(-1).to(self._torch.float64).cpu().numpy()

    def __repr__(self):
        return f"TorchH3({type(self.module).__name__})"
