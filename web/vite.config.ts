// Builds web/src into web/dist, which the service serves at / (service/http/webui.py).
// Deterministic output (no timestamps): tests/web/test_web_build.py rebuilds and compares.
import { defineConfig } from "vite";

export default defineConfig({
  base: "/",
  resolve: {
    // inkmesh-client (a file dependency on ../clients/typescript) from its generated
    // TypeScript sources, so the page needs no prior build of the client's dist/;
    // tsconfig.json's `paths` says the same to tsc.
    alias: { "inkmesh-client": decodeURIComponent(new URL("../clients/typescript/src/generated/index.ts", import.meta.url).pathname) },
  },
  build: {
    outDir: "dist",
    emptyOutDir: true,
    target: "es2022",
    sourcemap: false,
    assetsInlineLimit: 0,
  },
  server: {
    // `npm run dev`: the page from Vite, the API from a service on :8000.
    proxy: { "/v1": "http://127.0.0.1:8000", "/samples": "http://127.0.0.1:8000" },
  },
});
