"""all-MiniLM-L6-v2 in numpy: sentence-transformers' pipeline for that model, without torch.

Why: the default path embeds a few dozen new names per house, and importing torch and
sentence-transformers to do so cost seconds (6.8 s measured) before the first matrix product.
The model is small (6 BERT layers of width 384), so a numpy forward pass over the package's
safetensors weights, with Hugging Face's Rust ``tokenizers`` reading the package's own
``tokenizer.json``, takes milliseconds for a house and needs neither.

It is the same computation as sentence-transformers' modules for that folder
(``modules.json``: Transformer, mean Pooling, Normalize): the texts are stripped, tokenised with
``[CLS]``/``[SEP]`` and truncated at ``max_seq_length`` (``sentence_bert_config.json``), padded
per batch with attention masked; the BERT encoder in float32 (post-layer-norm, exact erf GELU
as ``hidden_act: gelu``); the token states averaged over the attention mask; each vector
divided by its L2 norm. ``tests/llm/test_minilm.py`` checks the vectors against
sentence-transformers' on a few hundred names when torch is installed.
"""

from __future__ import annotations

import json
import mmap
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path

import numpy as np

from tidyscene.special import erf

#: safetensors' dtype names -> numpy's (little-endian, as the format stores them)
_DTYPES = {"F64": "<f8", "F32": "<f4", "F16": "<f2", "I64": "<i8", "I32": "<i4"}


def read_safetensors(path: str | Path) -> dict[str, np.ndarray]:
    """A safetensors file's tensors as read-only numpy views of the file, memory-mapped.

    ``safetensors.numpy.load_file`` copies all 90 MB of MiniLM into memory, a tenth of a
    second of every run that embeds a new name; half of it is the word embeddings, of which
    a house's names read a few hundred rows. The format is an 8-byte little-endian header
    length, a JSON header (each tensor's dtype, shape and byte range) and the data, so the
    views are the file's bytes, read as the forward pass touches them (the values are
    load_file's: ``tests/llm/test_minilm.py``)."""
    with open(path, "rb") as f:
        buf = mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)
    n = int.from_bytes(buf[:8], "little")
    header = json.loads(buf[8:8 + n])
    out = {}
    for name, t in header.items():
        if name == "__metadata__":
            continue
        if t["dtype"] not in _DTYPES:
            raise ValueError(f"{path}: tensor {name!r} has dtype {t['dtype']}, not read here")
        start, end = t["data_offsets"]
        dtype = np.dtype(_DTYPES[t["dtype"]])
        out[name] = np.frombuffer(buf, dtype=dtype, count=(end - start) // dtype.itemsize,
                                  offset=8 + n + start).reshape(t["shape"])
    return out


class MiniLM:
    """A BERT sentence encoder read from a sentence-transformers folder (the MiniLM one).

    Only what that folder uses is supported: absolute positions, mean pooling, a Normalize
    module; anything else is refused when loading rather than computed differently."""

    def __init__(self, folder: str | Path):
        from tokenizers import Tokenizer

        folder = Path(folder)
        cfg = json.loads((folder / "config.json").read_text(encoding="utf-8"))
        st = json.loads((folder / "sentence_bert_config.json").read_text(encoding="utf-8"))
        pool = json.loads((folder / "1_Pooling" / "config.json").read_text(encoding="utf-8"))
        modules = json.loads((folder / "modules.json").read_text(encoding="utf-8"))
        kinds = [m["type"].rsplit(".", 1)[-1] for m in modules]
        ok = (
            cfg.get("model_type") == "bert"
            and cfg.get("hidden_act") == "gelu"
            and cfg.get("position_embedding_type", "absolute") == "absolute"
            and kinds[:2] == ["Transformer", "Pooling"]
            and set(kinds[2:]) <= {"Normalize"}
            and pool.get("pooling_mode_mean_tokens")
            and not any(v for k, v in pool.items() if k.startswith("pooling_mode_")
                        and k != "pooling_mode_mean_tokens")
        )
        if not ok:
            raise ValueError(f"{folder} is not a mean-pooled BERT sentence encoder")
        self.normalize = "Normalize" in kinds
        self.layers = int(cfg["num_hidden_layers"])
        self.heads = int(cfg["num_attention_heads"])
        self.eps = float(cfg["layer_norm_eps"])
        self.max_len = int(st.get("max_seq_length") or cfg["max_position_embeddings"])
        self.tokenizer = Tokenizer.from_file(str(folder / "tokenizer.json"))
        self.tokenizer.no_padding()
        self.tokenizer.enable_truncation(max_length=self.max_len)
        self.w = read_safetensors(folder / "model.safetensors")
        self.dim = int(cfg["hidden_size"])

    # ------------------------------------------------------------------ the network
    def _layer_norm(self, x: np.ndarray, name: str) -> np.ndarray:
        mean = x.mean(-1, keepdims=True)
        var = np.square(x - mean).mean(-1, keepdims=True)
        y = (x - mean) / np.sqrt(var + np.float32(self.eps))
        return y * self.w[f"{name}.weight"] + self.w[f"{name}.bias"]

    def _dense(self, x: np.ndarray, name: str) -> np.ndarray:
        return x @ self.w[f"{name}.weight"].T + self.w[f"{name}.bias"]

    def _forward(self, ids: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """Token states (B, L, D) of a padded batch."""
        w = self.w
        b, n = ids.shape
        x = (w["embeddings.word_embeddings.weight"][ids]
             + w["embeddings.position_embeddings.weight"][:n][None]
             + w["embeddings.token_type_embeddings.weight"][0])
        x = self._layer_norm(x, "embeddings.LayerNorm")
        h, d = self.heads, self.dim // self.heads
        # additive mask over the keys, as transformers builds it (dtype's min where padded)
        bias = np.where(mask[:, None, None, :] > 0, np.float32(0),
                        np.finfo(np.float32).min).astype(np.float32)
        scale = np.float32(1.0 / np.sqrt(d))
        for i in range(self.layers):
            p = f"encoder.layer.{i}"

            def heads(t: np.ndarray) -> np.ndarray:
                return t.reshape(b, n, h, d).transpose(0, 2, 1, 3)

            q = heads(self._dense(x, f"{p}.attention.self.query"))
            k = heads(self._dense(x, f"{p}.attention.self.key"))
            v = heads(self._dense(x, f"{p}.attention.self.value"))
            s = (q @ k.transpose(0, 1, 3, 2)) * scale + bias
            s = np.exp(s - s.max(-1, keepdims=True))
            s /= s.sum(-1, keepdims=True)
            ctx = (s @ v).transpose(0, 2, 1, 3).reshape(b, n, h * d)
            x = self._layer_norm(self._dense(ctx, f"{p}.attention.output.dense") + x,
                                 f"{p}.attention.output.LayerNorm")
            u = self._dense(x, f"{p}.intermediate.dense")
            u = u * np.float32(0.5) * (np.float32(1.0) + erf(u * np.float32(1 / np.sqrt(2))))
            x = self._layer_norm(self._dense(u, f"{p}.output.dense") + x,
                                 f"{p}.output.LayerNorm")
        return x

    def encode(self, texts: list[str] | tuple[str, ...], batch_size: int = 64) -> np.ndarray:
        """Sentence vectors, shape (len(texts), D), float32; L2-normalised (as the folder's
        Normalize module) and in the order given. Batches hold texts of similar length
        (sorted, as sentence-transformers does), so little is spent on padding."""
        def by_length(enc: list) -> Iterator[list[int]]:
            order = sorted(range(len(enc)), key=lambda i: -len(enc[i].ids))
            for s in range(0, len(order), batch_size):
                yield order[s:s + batch_size]

        return self._encode(texts, by_length)

    def encode_unpadded(self, texts: list[str] | tuple[str, ...],
                        batch_size: int = 64) -> np.ndarray:
        """:meth:`encode`'s vectors with no padding: a batch holds texts of one token count.

        Why: padding a batch to its longest text changes the last bits of the shorter ones'
        vectors (the attention's sums run over the padded length), so a text's vector from
        :meth:`encode` depends on the texts it was batched with. Without padding each row
        is computed over its own tokens alone, the same whatever else is in its batch
        (``tests/llm/test_minilm.py`` checks it against one text at a time), so vectors
        computed by different processes for different sets of texts agree bit for bit; and
        no product is spent on padding."""
        def by_token_count(enc: list) -> Iterator[list[int]]:
            same: dict[int, list[int]] = {}
            for i, e in enumerate(enc):
                same.setdefault(len(e.ids), []).append(i)
            for _, rows in sorted(same.items()):
                for s in range(0, len(rows), batch_size):
                    yield rows[s:s + batch_size]

        return self._encode(texts, by_token_count)

    def _encode(self, texts: list[str] | tuple[str, ...],
                batches: Callable[[list], Iterable[list[int]]]) -> np.ndarray:
        """The vectors of ``texts``, computed in the batches of rows ``batches`` makes of
        their tokenisations (:meth:`encode`, :meth:`encode_unpadded`)."""
        out = np.zeros((len(texts), self.dim), dtype=np.float32)
        if not texts:
            return out
        from threadpoolctl import threadpool_limits

        # one BLAS thread: the matrices of a batch of short names are small, and on a busy
        # machine OpenBLAS's threads spin waiting for each other (measured under load 40 on
        # 2 cores: 100 names took 1.2 s of CPU on one thread, over 300 s on the default two)
        with threadpool_limits(limits=1, user_api="blas"):
            enc = self.tokenizer.encode_batch([str(t).strip() for t in texts])
            for rows in batches(enc):
                self._batch(enc, rows, out)
        return out

    def _batch(self, enc: list, rows: list[int], out: np.ndarray) -> None:
        """The vectors of the tokenised texts ``enc[rows]`` into ``out[rows]``, padded to the
        longest of them."""
        n = max(len(enc[i].ids) for i in rows)
        ids = np.zeros((len(rows), n), dtype=np.int64)
        mask = np.zeros((len(rows), n), dtype=np.float32)
        for j, i in enumerate(rows):
            t = enc[i].ids
            ids[j, :len(t)] = t
            mask[j, :len(t)] = 1.0
        x = self._forward(ids, mask)
        m = mask[:, :, None]
        pooled = (x * m).sum(1) / np.maximum(m.sum(1), np.float32(1e-9))
        if self.normalize:
            norm = np.sqrt(np.square(pooled).sum(-1, keepdims=True))
            pooled = pooled / np.maximum(norm, np.float32(1e-12))
        out[rows] = pooled
