#!/usr/bin/python3
"""Builds tiny_reid.onnx, the model of tests/tracker/onnx_embedder_test.cc, with the onnx package
(Debian's python3-onnx; no torch needed): input "input" 1 x 3 x 256 x 128 (ImageNet-normalised RGB),
GlobalAveragePool -> Flatten -> MatMul with W (3 x 8). The output for a crop is therefore
sum_c mean_c(normalised channel c) * W[c][j], which the test computes by hand.
W[c][j] = (c + 1) * (j - 3.5) / 10 + 0.01 * c * j."""
import os

import onnx
from onnx import TensorProto, helper

here = os.path.dirname(os.path.abspath(__file__))
dim = 8
weights = [(c + 1) * (j - 3.5) / 10 + 0.01 * c * j for c in range(3) for j in range(dim)]

graph = helper.make_graph(
    nodes=[
        helper.make_node("GlobalAveragePool", ["input"], ["pooled"]),
        helper.make_node("Flatten", ["pooled"], ["flat"], axis=1),
        helper.make_node("MatMul", ["flat", "W"], ["feature"]),
    ],
    name="tiny_reid",
    inputs=[helper.make_tensor_value_info("input", TensorProto.FLOAT, [1, 3, 256, 128])],
    outputs=[helper.make_tensor_value_info("feature", TensorProto.FLOAT, [1, dim])],
    initializer=[helper.make_tensor("W", TensorProto.FLOAT, [3, dim], weights)],
)
model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 11)], producer_name="tgrsim tests")
model.ir_version = 7
onnx.checker.check_model(model)
onnx.save(model, os.path.join(here, "tiny_reid.onnx"))
