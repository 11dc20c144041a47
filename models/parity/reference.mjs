// Writes the parity references models/parity/<name>.json: the outputs of each recipe's
// TF.js graph model (models/recipes.json), run by the pure-JS @tensorflow/tfjs CPU backend on
// a fixed input that tests/tools/model_import/parity_test.cc rebuilds exactly in C++.
//
// Not part of the build or CI (no Node there). To regenerate, once:
//   npm install --prefix /tmp/tfjs @tensorflow/tfjs@4.22.0
//   node models/parity/reference.mjs --npm build/npm/node_modules [--tfjs /tmp/tfjs] [--only NAME]
//
// Input (NHWC [1,H,W,3], element (y, x, c)): t = (3x + 2y + 85c) mod 510, a triangle wave
// tri = t <= 255 ? t : 510 - t (an integer 0..255), mapped to the recipe's range in double
// precision and rounded to float32: "0..255" -> tri, "0..1" -> tri / 255,
// "-1..1" -> tri / 127.5 - 1. MoveNet's int32 input gets the integers themselves.
//
// Output per tensor (NHWC for rank 4): shape, sum (double), min, max and `values`: the flat
// elements k * stride for k = 0, 1, ... (stride 1, all of them, up to 4096 elements; else the
// smallest stride >= size / 1000 that is coprime with the last dimension, so that every
// channel is sampled). Values are float32, written with 9 significant digits (exact).
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';

const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => {
  if (a.startsWith('--')) acc.push([a.slice(2), all[i + 1]]);
  return acc;
}, []));
const here = path.dirname(fileURLToPath(import.meta.url));
const npmDir = args.npm ?? 'build/npm/node_modules';
const tfjsPrefix = args.tfjs ?? '/tmp/tfjs';
const require = createRequire(path.join(path.resolve(tfjsPrefix), 'node_modules', 'noop.js'));
const tf = require('@tensorflow/tfjs');
const tfjsVersion = require('@tensorflow/tfjs/package.json').version;

export function inputValue(y, x, c, range) {
  const t = (3 * x + 2 * y + 85 * c) % 510;
  const tri = t <= 255 ? t : 510 - t;
  if (range === '0..255') return tri;
  if (range === '0..1') return tri / 255;
  if (range === '-1..1') return tri / 127.5 - 1;
  throw new Error(`unknown range ${range}`);
}

const kBytes = { float32: 4, int32: 4, float16: 2, uint16: 2, uint8: 1 };

// A model exported at one input size and run at another (a recipe's smaller palm input):
// TF.js checks the input against the exported Placeholder shape and takes the output_shape
// of each Conv2DBackpropInput as the exported constant, so both are set for the recipe's
// input; the output_shapes' spatial dims are scaled by the recipe's input over the exported one (the networks
// are fully convolutional), written into the weights before loading.
function rescaleTransposedConvolutions(json, specs, data, recipeInput) {
  const placeholder = json.modelTopology.node.find((n) => n.op === 'Placeholder');
  const dims = placeholder.attr.shape.shape.dim.map((d) => Number(d.size));
  const ry = recipeInput.height / dims[1], rx = recipeInput.width / dims[2];
  if (ry === 1 && rx === 1) return;
  placeholder.attr.shape.shape.dim[1].size = String(recipeInput.height);
  placeholder.attr.shape.shape.dim[2].size = String(recipeInput.width);
  const offsets = {};
  let offset = 0;
  for (const spec of specs) {
    offsets[spec.name] = { offset, spec };
    const count = spec.shape.reduce((a, b) => a * b, 1);
    offset += count * kBytes[spec.quantization ? spec.quantization.dtype : spec.dtype];
  }
  for (const node of json.modelTopology.node.filter((n) => n.op === 'Conv2DBackpropInput')) {
    const { offset: at, spec } = offsets[node.input[0]];
    if (spec.dtype !== 'int32' || spec.quantization) throw new Error(`${node.name}: output_shape is not plain int32`);
    const shape = new Int32Array(data.buffer, data.byteOffset + at, 4);
    shape[1] = Math.round(shape[1] * ry);
    shape[2] = Math.round(shape[2] * rx);
  }
}

function ioHandler(modelJson, recipeInput) {
  return {
    load: async () => {
      const json = JSON.parse(fs.readFileSync(modelJson, 'utf8'));
      const specs = [];
      const buffers = [];
      for (const group of json.weightsManifest) {
        for (const p of group.paths) buffers.push(fs.readFileSync(path.join(path.dirname(modelJson), p)));
        specs.push(...group.weights);
      }
      const data = Buffer.concat(buffers);
      rescaleTransposedConvolutions(json, specs, data, recipeInput);
      return {
        modelTopology: json.modelTopology, format: json.format, generatedBy: json.generatedBy,
        convertedBy: json.convertedBy, signature: json.signature, userDefinedMetadata: json.userDefinedMetadata,
        weightSpecs: specs, weightData: data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength),
      };
    },
  };
}

function gcd(a, b) { return b === 0 ? a : gcd(b, a % b); }

function summarise(shape, data) {
  const size = data.length;
  let stride = 1;
  if (size > 4096) {
    stride = Math.ceil(size / 1000);
    while (gcd(stride, shape[shape.length - 1]) !== 1) stride += 1;
  }
  let sum = 0, min = Infinity, max = -Infinity;
  for (const v of data) { sum += v; min = Math.min(min, v); max = Math.max(max, v); }
  const values = [];
  for (let i = 0; i < size; i += stride) values.push(Number(data[i].toPrecision(9)));
  return { shape, sum, min, max, stride, values };
}

await tf.setBackend('cpu');
const recipes = JSON.parse(fs.readFileSync(path.join(here, '..', 'recipes.json'), 'utf8')).models;
for (const r of recipes) {
  if (args.only && r.name !== args.only) continue;
  const modelJson = path.join(npmDir, r.package, r.model_json);
  const model = await tf.loadGraphModel(ioHandler(modelJson, r.input));
  const placeholder = JSON.parse(fs.readFileSync(modelJson, 'utf8')).modelTopology.node.find((n) => n.op === 'Placeholder');
  const isInt = placeholder.attr.dtype.type === 'DT_INT32';
  const { height: H, width: W, range } = r.input;
  const values = new (isInt ? Int32Array : Float32Array)(H * W * 3);
  for (let y = 0; y < H; ++y) for (let x = 0; x < W; ++x) for (let c = 0; c < 3; ++c)
    values[(y * W + x) * 3 + c] = inputValue(y, x, c, range);
  const input = tf.tensor(values, [1, H, W, 3], isInt ? 'int32' : 'float32');
  const started = Date.now();
  const outs = model.execute({ [placeholder.name]: input }, r.outputs.map((o) => o.tensor));
  const ms = Date.now() - started;
  const result = {
    model: r.name, package: `${r.package}@${r.version}`, tfjs: tfjsVersion, backend: tf.getBackend(),
    input: { shape: [1, H, W, 3], range, formula: 't = (3x + 2y + 85c) mod 510; tri = t <= 255 ? t : 510 - t' },
    outputs: {},
  };
  (Array.isArray(outs) ? outs : [outs]).forEach((t, i) => {
    result.outputs[r.outputs[i].name] = summarise(t.shape, t.dataSync());
  });
  const file = path.join(here, `${r.name}.json`);
  fs.writeFileSync(file, JSON.stringify(result) + '\n');
  console.log(`${r.name}: ${ms} ms, ${fs.statSync(file).size} bytes -> ${file}`);
  tf.dispose([input, outs]);
}
