"""Where training computes (machagrasp/training/device.py): the device choice, the process-group backend, the
mixed precision, the preset for the device, and batches moved to it. This machine has no GPU, so CUDA is
simulated by patching what torch reports; the CUDA path itself is exercised only where a GPU is."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
import torch

from machagrasp.cli import main as cli_main
from machagrasp.errors import ConfigError
from machagrasp.hand import hand_batch, load_hand
from machagrasp.training import distributed
from machagrasp.training.device import (
    amp_dtype,
    autocast,
    process_group_backend,
    resolve_device,
    resolve_preset,
    to_device,
)

CUDA = torch.device("cuda", 0)
CPU = torch.device("cpu")


@pytest.fixture
def fake_gpus(monkeypatch: pytest.MonkeyPatch):
    """Torch reports ``n`` CUDA GPUs (bfloat16-capable unless told otherwise)."""

    def make(n: int, bf16: bool = True) -> None:
        monkeypatch.setattr(torch.cuda, "is_available", lambda: n > 0)
        monkeypatch.setattr(torch.cuda, "device_count", lambda: n)
        monkeypatch.setattr(torch.cuda, "is_bf16_supported", lambda *a, **k: bf16)

    return make


def test_auto_is_the_cpu_without_a_gpu_and_cuda_with_one(fake_gpus, monkeypatch) -> None:
    fake_gpus(0)
    assert resolve_device("auto") == CPU and resolve_device("cpu") == CPU
    with pytest.raises(ConfigError, match="torch sees no CUDA GPU") as e:
        resolve_device("cuda")
    assert "--device cpu" in (e.value.fix or "")
    fake_gpus(2)
    monkeypatch.delenv("LOCAL_RANK", raising=False)
    assert resolve_device("auto") == CUDA and resolve_device("cpu") == CPU
    monkeypatch.setenv("LOCAL_RANK", "1")  # a torchrun process takes its own GPU
    assert resolve_device("cuda") == torch.device("cuda", 1)
    monkeypatch.setenv("LOCAL_RANK", "2")
    with pytest.raises(ConfigError, match="no GPU of its own"):
        resolve_device("auto")
    with pytest.raises(ConfigError, match="unknown device"):
        resolve_device("tpu")  # type: ignore[arg-type]


def test_nccl_between_gpus_and_gloo_between_cpus(monkeypatch) -> None:
    assert process_group_backend(CUDA) == "nccl" and process_group_backend(CPU) == "gloo"
    joined: list[str] = []
    monkeypatch.setenv("WORLD_SIZE", "2")
    monkeypatch.setattr(torch.distributed, "is_initialized", lambda: False)
    monkeypatch.setattr(torch.distributed, "init_process_group", lambda backend: joined.append(backend))
    monkeypatch.setattr(torch.distributed, "get_rank", lambda: 1)
    assert distributed.init_distributed(CUDA) == (1, 2)
    assert distributed.init_distributed(CPU) == (1, 2)
    assert distributed.init_distributed() == (1, 2)
    assert joined == ["nccl", "gloo", "gloo"]
    monkeypatch.setenv("WORLD_SIZE", "1")  # a single process joins nothing
    assert distributed.init_distributed(CUDA) == (0, 1) and len(joined) == 3


def test_mixed_precision_only_where_it_is_safe(fake_gpus) -> None:
    fake_gpus(1, bf16=True)
    assert amp_dtype(CUDA) is torch.bfloat16 and amp_dtype(CPU) is None
    fake_gpus(1, bf16=False)  # float16 without a loss scaler would underflow: float32 instead
    assert amp_dtype(CUDA) is None
    with autocast(CPU):
        assert not torch.is_autocast_enabled()
        x = torch.ones(2, 2) @ torch.ones(2, 2)
    assert x.dtype == torch.float32


def test_the_paper_sizes_are_the_gpu_default() -> None:
    assert resolve_preset("auto", CPU, None) == "cpu"
    assert resolve_preset("auto", CUDA, None) == "paper-heads"  # the bundled autoencoder is cpu-sized
    assert resolve_preset("auto", CUDA, Path("paper_ae.safetensors")) == "paper"
    for p in ("cpu", "paper", "paper-heads"):
        assert resolve_preset(p, CUDA, None) == p and resolve_preset(p, CPU, None) == p  # type: ignore[arg-type]


def test_a_batch_moves_to_the_device_whole() -> None:
    """Tensors in tuples, lists, dicts and dataclasses (a hand batch) move; anything else is kept."""
    hb = hand_batch([load_hand("barrett")])
    moved = to_device((hb, [torch.zeros(2)], {"w": torch.ones(1)}, None, 3), torch.device("meta"))
    hb2, lst, d, none, three = moved
    assert type(hb2) is type(hb) and hb2 is not hb
    for f in dataclasses.fields(hb):
        assert getattr(hb2, f.name).device.type == "meta"
        assert getattr(hb, f.name).device.type == "cpu"  # the original is untouched
    assert lst[0].device.type == "meta" and d["w"].device.type == "meta"
    assert none is None and three == 3 and isinstance(lst, list)


@pytest.mark.parametrize("command", ["train", "finetune", "pretrain-objects"])
def test_every_training_command_takes_device(command: str, capsys) -> None:
    with pytest.raises(SystemExit):
        cli_main([command, "--help"])
    assert "--device {auto,cpu,cuda}" in capsys.readouterr().out


def test_asking_for_cuda_without_a_gpu_says_what_to_do(fake_gpus, tmp_path: Path, capsys) -> None:
    fake_gpus(0)
    rc = cli_main(["train", "--data", str(tmp_path), "--out", str(tmp_path / "run"), "--device", "cuda"])
    err = capsys.readouterr().err
    assert rc == 2 and "torch sees no CUDA GPU" in err and "--device cpu" in err
    assert not (tmp_path / "run").exists()  # nothing was started
