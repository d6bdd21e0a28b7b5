import { catmullRom, drawPath } from "../lib/index.js";

const canvas = document.querySelector<HTMLCanvasElement>("#stage")!;
const ctx = canvas.getContext("2d")!;
const curve = catmullRom([[60, 300], [200, 80], [340, 320], [480, 90], [600, 260]], { alpha: 0.5 });
ctx.lineWidth = 3;
ctx.strokeStyle = "#2563eb";
ctx.beginPath();
drawPath(curve, ctx);
ctx.stroke();
canvas.dataset.ready = "true";
