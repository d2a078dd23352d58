#!/usr/bin/python3
"""Builds the small HuBERT equivalence fixtures under tests/data/hubert/.

Two random-weight models are made with torchaudio (Debian's python3-torchaudio 0.13):
  base_like  - group-norm feature extractor, post-norm transformer (HuBERT/wav2vec2 base shape),
               HF names without prefix, weight norm as weight_g/weight_v, do_normalize false,
               even positional-conv kernel (16).
  large_like - layer-norm extractor, pre-norm transformer (large shape, do_stable_layer_norm),
               conv bias, HF names with the "hubert." prefix, weight norm as
               parametrizations.weight.original0/1, do_normalize true, odd kernel (15).
Each is written in the Hugging Face layout (config.json, preprocessor_config.json,
model.safetensors written by hand: 8-byte little-endian header length, JSON header, raw bytes).
The same weights are also saved as torch.save() state dicts: base_like in torchaudio naming and
large_like in fairseq naming, to test the .pt loaders.

Expected outputs are torchaudio's Wav2Vec2Model.extract_features on input.npy (after HF's
zero-mean unit-variance normalisation for large_like), one (frames, channels) npy per layer.

Run from anywhere:  /usr/bin/python3 tools/make_hubert_fixtures.py [OUT_DIR]
"""
import argparse
import json
import os
import struct
import sys

import numpy as np
import torch
import torchaudio

HIDDEN = 32
CONV = [(32, 10, 5)] + [(32, 3, 2)] * 4 + [(32, 2, 2)] * 2
LAYERS = 3
HEADS = 4
FFN = 64
GROUPS = 4
SAMPLES = 20000  # 1.25 s at 16 kHz; not a multiple of the hop, so the conv tail is exercised


def build(extractor_mode, conv_bias, layer_norm_first, pos_kernel):
    model = torchaudio.models.wav2vec2_model(
        extractor_mode=extractor_mode, extractor_conv_layer_config=CONV, extractor_conv_bias=conv_bias,
        encoder_embed_dim=HIDDEN, encoder_projection_dropout=0.0, encoder_pos_conv_kernel=pos_kernel,
        encoder_pos_conv_groups=GROUPS, encoder_num_layers=LAYERS, encoder_num_heads=HEADS,
        encoder_attention_dropout=0.0, encoder_ff_interm_features=FFN, encoder_ff_interm_dropout=0.0,
        encoder_dropout=0.0, encoder_layer_norm_first=layer_norm_first, encoder_layer_drop=0.0,
        aux_num_out=None)
    # Non-trivial values everywhere (norm gains != 1, biases != 0) so every tensor's loading shows.
    with torch.no_grad():
        for name, p in model.named_parameters():
            if name.endswith("weight_g"):
                p.copy_(p.abs() * (0.5 + torch.rand_like(p)))
            elif "norm" in name and name.endswith("weight"):
                p.copy_(1.0 + 0.2 * torch.randn_like(p))
            elif name.endswith("bias"):
                p.copy_(0.1 * torch.randn_like(p))
    return model.eval()


def hf_name(name):
    """torchaudio parameter name -> Hugging Face HubertModel name (no prefix)."""
    name = name.replace("encoder.feature_projection.", "feature_projection.")
    return name.replace("encoder.transformer.", "encoder.")


def fairseq_name(name):
    """HF name -> fairseq name, for the fairseq-style state dict."""
    import re
    rules = [
        (r"^feature_extractor\.conv_layers\.(\d+)\.conv\.", r"feature_extractor.conv_layers.\1.0."),
        (r"^feature_extractor\.conv_layers\.(\d+)\.layer_norm\.", r"feature_extractor.conv_layers.\1.2.1."),
        (r"^feature_projection\.projection\.", "post_extract_proj."),
        (r"^feature_projection\.layer_norm\.", "layer_norm."),
        (r"^encoder\.pos_conv_embed\.conv\.", "encoder.pos_conv.0."),
        (r"^encoder\.layers\.(\d+)\.attention\.", r"encoder.layers.\1.self_attn."),
        (r"^encoder\.layers\.(\d+)\.layer_norm\.", r"encoder.layers.\1.self_attn_layer_norm."),
        (r"^encoder\.layers\.(\d+)\.feed_forward\.intermediate_dense\.", r"encoder.layers.\1.fc1."),
        (r"^encoder\.layers\.(\d+)\.feed_forward\.output_dense\.", r"encoder.layers.\1.fc2."),
    ]
    for pattern, target in rules:
        new = re.sub(pattern, target, name)
        if new != name:
            return new
    return name


def write_safetensors(path, tensors):
    header, blobs, offset = {}, [], 0
    for name, t in tensors.items():
        data = t.detach().contiguous().to(torch.float32).numpy().astype("<f4").tobytes()
        header[name] = {"dtype": "F32", "shape": list(t.shape), "data_offsets": [offset, offset + len(data)]}
        blobs.append(data)
        offset += len(data)
    header["__metadata__"] = {"format": "pt"}
    text = json.dumps(header, separators=(",", ":"))
    text += " " * ((8 - (8 + len(text)) % 8) % 8)
    with open(path, "wb") as f:
        f.write(struct.pack("<Q", len(text)))
        f.write(text.encode("utf-8"))
        for b in blobs:
            f.write(b)


def hf_config(extractor_mode, conv_bias, layer_norm_first, pos_kernel):
    return {
        "architectures": ["HubertModel"], "model_type": "hubert",
        "conv_dim": [c[0] for c in CONV], "conv_kernel": [c[1] for c in CONV], "conv_stride": [c[2] for c in CONV],
        "conv_bias": conv_bias, "feat_extract_norm": "group" if extractor_mode == "group_norm" else "layer",
        "feat_extract_activation": "gelu", "feat_proj_layer_norm": True,
        "hidden_size": HIDDEN, "num_hidden_layers": LAYERS, "num_attention_heads": HEADS,
        "intermediate_size": FFN, "hidden_act": "gelu", "do_stable_layer_norm": layer_norm_first,
        "num_conv_pos_embeddings": pos_kernel, "num_conv_pos_embedding_groups": GROUPS,
        "layer_norm_eps": 1e-5, "hidden_dropout": 0.1, "attention_dropout": 0.1, "activation_dropout": 0.1,
        "feat_proj_dropout": 0.1, "layerdrop": 0.1,
    }


def write_json(path, obj):
    with open(path, "w") as f:
        json.dump(obj, f, indent=2, sort_keys=True)
        f.write("\n")


def normalize(wave):
    return (wave - wave.mean()) / torch.sqrt(wave.var(unbiased=False) + 1e-7)


def make(out, name, extractor_mode, conv_bias, layer_norm_first, pos_kernel, do_normalize, prefix,
         parametrizations, wave):
    model = build(extractor_mode, conv_bias, layer_norm_first, pos_kernel)
    folder = os.path.join(out, name)
    os.makedirs(folder, exist_ok=True)
    hf = {}
    for key, value in model.state_dict().items():
        if key.startswith("aux."):
            continue
        key = hf_name(key)
        if parametrizations:
            key = key.replace("conv.weight_g", "conv.parametrizations.weight.original0")
            key = key.replace("conv.weight_v", "conv.parametrizations.weight.original1")
        hf[prefix + key] = value
    hf[prefix + "masked_spec_embed"] = torch.rand(HIDDEN)  # present in real checkpoints, unused here
    write_safetensors(os.path.join(folder, "model.safetensors"), hf)
    write_json(os.path.join(folder, "config.json"), hf_config(extractor_mode, conv_bias, layer_norm_first, pos_kernel))
    write_json(os.path.join(folder, "preprocessor_config.json"), {
        "do_normalize": do_normalize, "feature_extractor_type": "Wav2Vec2FeatureExtractor", "feature_size": 1,
        "padding_side": "right", "padding_value": 0, "return_attention_mask": False, "sampling_rate": 16000})

    x = normalize(wave) if do_normalize else wave
    with torch.no_grad():
        layers, _ = model.extract_features(x.unsqueeze(0))
        conv, _ = model.feature_extractor(x.unsqueeze(0), None)
    for k, y in enumerate(layers, start=1):
        np.save(os.path.join(out, f"{name}_layer{k}.npy"), np.ascontiguousarray(y[0].numpy(), dtype="<f4"))
    np.save(os.path.join(out, f"{name}_conv.npy"), np.ascontiguousarray(conv[0].numpy(), dtype="<f4"))
    return model


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "tests", "data", "hubert")
    os.makedirs(out, exist_ok=True)
    torch.manual_seed(5)
    t = torch.arange(SAMPLES, dtype=torch.float32) / 16000.0
    wave = 0.3 * torch.sin(2 * torch.pi * 220 * t) * torch.sin(2 * torch.pi * 3 * t) + 0.05 * torch.randn(SAMPLES)
    wave = wave + 0.02  # a DC offset, so normalisation visibly matters
    np.save(os.path.join(out, "input.npy"), wave.numpy().astype("<f4"))

    base = make(out, "base_like", "group_norm", False, False, 16, False, "", False, wave)
    large = make(out, "large_like", "layer_norm", True, True, 15, True, "hubert.", True, wave)

    # torchaudio-named state dict of base_like, with its config.json beside it.
    folder = os.path.join(out, "base_like_torchaudio")
    os.makedirs(folder, exist_ok=True)
    torch.save(base.state_dict(), os.path.join(folder, "model.pt"))
    write_json(os.path.join(folder, "config.json"), hf_config("group_norm", False, False, 16))
    # fairseq-named state dict of large_like, nested under "model" as in fairseq checkpoints.
    folder = os.path.join(out, "large_like_fairseq")
    os.makedirs(folder, exist_ok=True)
    fs = {fairseq_name(hf_name(k)): v for k, v in large.state_dict().items() if not k.startswith("aux.")}
    # fairseq also stores its training arguments as Python objects; the C++ reader must skip them.
    args = argparse.Namespace(arch="hubert", normalize=True, label_rate=50.0)
    torch.save({"args": args, "model": fs, "optimizer_history": [{"num_updates": 0}]},
               os.path.join(folder, "checkpoint.pt"))
    write_json(os.path.join(folder, "config.json"), hf_config("layer_norm", True, True, 15))
    write_json(os.path.join(folder, "preprocessor_config.json"), {"do_normalize": True, "sampling_rate": 16000})
    print("fixtures written to", os.path.abspath(out))


if __name__ == "__main__":
    main()
