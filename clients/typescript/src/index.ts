// inkmesh-client: the generated SDK (src/generated, from ../../openapi.json) and the fetch
// client it runs on. ESM, no runtime dependencies: runs in Node 20+ and in browsers.
export * from "./generated/index.js";
export { createClient, createConfig } from "./generated/client/index.js";
export type { Client, Config, RequestResult } from "./generated/client/index.js";
