// Open play_glb.html (served at argv[2]) in Debian's Chromium through playwright-core,
// wait for the renders and write them as render_<i>.png, with info.json, into argv[3].
const { chromium } = require("playwright-core");
const fs = require("fs");
const path = require("path");

(async () => {
  const [url, outDir, userDir] = process.argv.slice(2);
  const browser = await chromium.launchPersistentContext(userDir, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
  });
  try {
    const page = await browser.newPage();
    const messages = [];
    page.on("console", (m) => messages.push(`${m.type()}: ${m.text()}`));
    page.on("pageerror", (e) => messages.push(`pageerror: ${e.message}`));
    await page.goto(url);
    await page.waitForFunction(() => window.renders || window.failure, null, { timeout: 60000 });
    const result = await page.evaluate(() => ({ failure: window.failure || null, info: window.info || null,
                                                renders: window.renders || [] }));
    result.renders.forEach((dataUrl, i) => {
      fs.writeFileSync(path.join(outDir, `render_${i}.png`), Buffer.from(dataUrl.split(",")[1], "base64"));
    });
    fs.writeFileSync(path.join(outDir, "info.json"),
                     JSON.stringify({ failure: result.failure, info: result.info, console: messages }, null, 1));
  } finally {
    await browser.close();
  }
})().catch((error) => { console.error(error); process.exit(1); });
