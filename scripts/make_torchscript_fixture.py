#!/usr/bin/python3
"""Writes the TorchScript test fixture of tests/learn (run once; the outputs are
committed, so the tests need only libtorch, not PyTorch).

    /usr/bin/python3 scripts/make_torchscript_fixture.py tests/learn/data

Writes tiny_torchscript.pt (a scripted model with scout's H3 input contract:
[B, 2, 50, 50] float -> [B, 1]), its card tiny_torchscript.card.json, and
tiny_torchscript.expected.json: the outputs for the three inputs the C++ test
builds (all zeros; all ones; 1 where (c*2500 + y*50 + x) % 7 == 0).
"""
import json
import pathlib
import sys

import torch


class Tiny(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.conv = torch.nn.Conv2d(2, 1, 3, stride=5)
        with torch.no_grad():
            self.conv.weight.copy_(torch.arange(18, dtype=torch.float32).reshape(1, 2, 3, 3) / 10 - 0.8)
            self.conv.bias.fill_(0.5)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.conv(x).mean(dim=(1, 2, 3)) * 2.0 + x[:, 1].sum(dim=(1, 2)) / 100.0
        return y.unsqueeze(1)


def inputs() -> torch.Tensor:
    x = torch.zeros(3, 2, 50, 50)
    x[1] = 1.0
    flat = torch.arange(2 * 50 * 50).reshape(2, 50, 50)
    x[2] = (flat % 7 == 0).float()
    return x


def main() -> None:
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "tests/learn/data")
    out.mkdir(parents=True, exist_ok=True)
    model = torch.jit.script(Tiny().eval())
    torch.jit.save(model, str(out / "tiny_torchscript.pt"))
    with torch.no_grad():
        expected = model(inputs()).squeeze(1).tolist()
    (out / "tiny_torchscript.card.json").write_text(
        json.dumps({"format": "torchscript", "d": 40, "made_by": "scripts/make_torchscript_fixture.py",
                    "torch": torch.__version__}, indent=1) + "\n")
    (out / "tiny_torchscript.expected.json").write_text(
        json.dumps({"inputs": ["zeros", "ones", "(c*2500 + y*50 + x) % 7 == 0"], "outputs": expected},
                   indent=1) + "\n")


if __name__ == "__main__":
    main()
