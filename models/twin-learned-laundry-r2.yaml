# Learned by `clothsep learn` (behaviors/lab/learner.py): the base statistics
# file's counts plus the grasp outcomes and observations that episode and
# calibration logs attest (ground truth), a Dirichlet posterior per table row
# (counts + the base's counts, smoothed with alpha below).  Grasp tables per
# action (so per direction), observation tables per area.  The logs (by
# sha256) and the counts added are in the provenance; samples whose truth
# could not be attributed were set apart, not counted.
format: clothsep-statistics/1
name: twin-laundry-seed13
provenance: |-
  Measured in the twin (clothsep 0.1.0): 1317 trials used, 3 discarded, 20 per cell, seed 13; plus the 440 trials of calibration-laundry-seed12.jsonl (sha256 e77e62e0ccae25e5), world laundry, frames counted by the project's perception; actions and settings from paper.yaml.
  Learned by clothsep learn (clothsep 0.1.0) on twin.yaml (sha256 7c87f3ded1a4ac094045600aa972235bee486c6311cc995359f05064f1e46275) from 500 logs (500 episode, 0 calibration): 5818 grasp samples and 12506 observation samples added, 482 grasp and 94 observation samples set apart.
  - log sha256 48830a24145d327de16da4b82e5308c551afaf9bf669ba8417dfe6c6d501e952 laundry-3-partial-seed4001.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 08bbcdfa2aa306b8ec4f851ab28cf99dc022d92de90ac8b0db0e8f8689dfb28c laundry-3-partial-seed4002.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 d031755736ca058a76ae26880b0e94e24b73dff2ee59d83f2db08b82d598f1c8 laundry-3-partial-seed4003.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 25f84228a9ea52383e7fa0f12eb21e434a99baec4875e316de79897089d04db9 laundry-3-partial-seed4004.jsonl (episode): grasp +28, observe +58, set apart 1 grasp / 0 observation
  - log sha256 4eebd5ab60d9608c773911aa13eeca37016d42adffcba73f2240625897e6fc7a laundry-3-partial-seed4005.jsonl (episode): grasp +31, observe +56, set apart 3 grasp / 12 observation
  - log sha256 d259dbbc5c39cce1c39c240e7986ec7d25bdd5110dfd917fbca2befcb3a39dee laundry-3-partial-seed4006.jsonl (episode): grasp +8, observe +16, set apart 0 grasp / 0 observation
  - log sha256 c8623b548ae1e6a7387d6f9b7f3967d49d4e0ba6a5043f8b059b02f503506572 laundry-3-partial-seed4007.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 97418fd41deeb81724a6f21690a338606400983a15634ba773fa25f684afb33a laundry-3-partial-seed4008.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 5b1edc7d4d2f146a725361126ae9f2a3c183164c46fb6559fb68d82bb09e37f4 laundry-3-partial-seed4009.jsonl (episode): grasp +6, observe +16, set apart 2 grasp / 0 observation
  - log sha256 b6585b0a6ae8352445c7faf71283eaaefccf19799a1ce7a2fe43b2cf84e9c90e laundry-3-partial-seed4010.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 f433896224251694ec97296b5b22f8ed959255d0dea5845cf9b6c338b418bae6 laundry-3-partial-seed4011.jsonl (episode): grasp +32, observe +66, set apart 1 grasp / 0 observation
  - log sha256 542b687b1a13e114b92a69b9f7b7d9ea6638b23f42c14ee10f24fb677e6ff960 laundry-3-partial-seed4012.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 8a7194a9c76288396627cfbd6d444963ef51c351cb73d5fd4a5e0c1970443adc laundry-3-partial-seed4013.jsonl (episode): grasp +20, observe +42, set apart 1 grasp / 0 observation
  - log sha256 0843e5f54b2667c4788348121232000cd8d8ac987ce287877d0c447f18d5c948 laundry-3-partial-seed4014.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 d8f07202173772527fd945e0570486b762527de6df422aad39f919ef35d783e4 laundry-3-partial-seed4015.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 e0abd97bf09ef4ec1773edc3d7d4d4c2a57d1a67171ba7a6d9e433afecaed2de laundry-3-partial-seed4016.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 640c74d3e18e10b516ba5b378473cfdb39e9fc5e0d9ae6adc81ccb33950c66f9 laundry-3-partial-seed4017.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 5f0d877290e06b73739ca77ff19ab5eecf95c10198bafbeb33feed6c871d400d laundry-3-partial-seed4018.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 4163c4bc75a78a8a4ac46e8f694702b690a3b401c9181838cbe6b1c86f6ab30c laundry-3-partial-seed4019.jsonl (episode): grasp +33, observe +70, set apart 2 grasp / 0 observation
  - log sha256 6d5dbaf15273b4430ac8e6903dfbd7bf97272073b7c2f51150c52ddeba8653c8 laundry-3-partial-seed4020.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 ee88c0d319fa9db88b23c9b7a5118c220da812c43c12e07677a1eac73bc68c9b laundry-3-partial-seed4021.jsonl (episode): grasp +38, observe +80, set apart 3 grasp / 2 observation
  - log sha256 e0e4847e9807ac912166d4d0a7494e3cd0a4c5697f8c12a0852e05531ebf13ba laundry-3-partial-seed4022.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 3c35cc9fe20e2ec717ea31bce9f675347e3ce1daee42ad6ec3325883b6cb1c7c laundry-3-partial-seed4023.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 71950687ce2323415d4ef6ee466c0f5122c19dce4ab86279105a831af89d364f laundry-3-partial-seed4024.jsonl (episode): grasp +36, observe +74, set apart 1 grasp / 0 observation
  - log sha256 aaf97bf24c0de5589bb7af3c9c779f9a2d4d8497b318fc3cdbd215222e045491 laundry-3-partial-seed4025.jsonl (episode): grasp +8, observe +16, set apart 0 grasp / 0 observation
  - log sha256 75ab02c19709ec62a92c1373b96faa02c21b8946be547debec6a61fac940cdb7 laundry-3-partial-seed4026.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 61480488c97c4aaaf9459a63a2a6d754940a8ffefdbb1027b2c113947c673873 laundry-3-partial-seed4027.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 6bcc33a13d4c5a4827e3f7a100f13530466dd83cc1ba6b56cfc9fdd04ee9229b laundry-3-partial-seed4028.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 f9ef1617de2d6142521e44da812593e9202cbc9b3be4a46ddcde40168f7211ce laundry-3-partial-seed4029.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 8ec2b97e4dcfab0adbf01f826bc52f08d468ed19a1f292ebc886d70e248db78c laundry-3-partial-seed4030.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 8e4d2ebe29af91d49f61ca4531411132a034f78c32307064e2150798698033d4 laundry-3-partial-seed4031.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 4819ca62836f186e11f873d6bbdff7298388b9aeb9259599a055728fde6ae006 laundry-3-partial-seed4032.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 37e60085f91c926675d910d2ed5bcf5bc9549625ac036a0248882df1b06b85af laundry-3-partial-seed4033.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 d701a1be017443b2902780a26da74c1af2541b1e65298fec308e69eb341d8c5f laundry-3-partial-seed4034.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 911c223ebda71b331e53eb50f3f449d031e027c24d15490860861139d1bf97b7 laundry-3-partial-seed4035.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 a67554ca1ce5df232b00a665e994f58676d241688e333682bf4629aacd27099a laundry-3-partial-seed4036.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 7215f77a8bf378d80d446c66192e5fa644997e50ba84fdb1db8111b953e3055d laundry-3-partial-seed4037.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 0ab0b775bda7d0360ab48fdaadf7e5d90e6cff3ced4b95226a191982dd926cc6 laundry-3-partial-seed4038.jsonl (episode): grasp +14, observe +32, set apart 2 grasp / 0 observation
  - log sha256 dae1b0ab2911345bb8505c22c80a9043bb467b27d3909f63e8135030fa1deba4 laundry-3-partial-seed4039.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 a04c377652bf8473f7be9a8b1da22a83e9597f40568e1d32a6f60a8110a10691 laundry-3-partial-seed4040.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 25f8477ebcb1fb5c9c67b020edf35375bee1b80d59e7e00656a90040e87f895a laundry-3-partial-seed4041.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 1279688b3b32ba4e748d700d36706ba3a73d42b648f5b8a0695f38289f78d1ab laundry-3-partial-seed4042.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 04fc25714440ff65f156fab08b4ce6fd525f04712e8aa41524186837352317aa laundry-3-partial-seed4043.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 2a93749909727a8229470be19ccdf71b1a78991aa18586607c2b6e4d01fbc629 laundry-3-partial-seed4044.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 f2fa250caa87fefce8373dbbf1ebdc92a26276ed099ce609afc0be7606f721ac laundry-3-partial-seed4045.jsonl (episode): grasp +22, observe +46, set apart 1 grasp / 0 observation
  - log sha256 407b557090e399f884fa0057fce4a41dc7f6b4c23aaea94d372212cb76ed1460 laundry-3-partial-seed4046.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 1f039beaf519263f79a41a7a873ebf841a8863a34ceb181e57321aae8d6e270e laundry-3-partial-seed4047.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 7633f06a943ca1caec9f0f4cf6737f1f7cc912b7365e1f545710d6fe00ba184c laundry-3-partial-seed4048.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 4d338df59a06d75157ae46e08c35999909cc79017cc30d94b9fe6cf814b91946 laundry-3-partial-seed4049.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 fc81e69561bb049ea21bb0de65345580745a1d3428bf2b4bd6539d94002be7d7 laundry-3-partial-seed4050.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 3e6614eca8d0ccfb316216bbe9483f02e2ad7edb7014c2736a54f4e4e8a2ed1d laundry-3-partial-seed4051.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 8c80c88335106f17579aa7f0e18cb639d854151c310d6d5795d724e1ffe0a9bb laundry-3-partial-seed4052.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 121ee22f1f09e670a0febbb0358a7718a2f09f5811d8c5535f32457022da0856 laundry-3-partial-seed4053.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 5abeb49aa7f319a1115b2a8864a8f864613a01bb19abe9f6080c37d833afeb4f laundry-3-partial-seed4054.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 6078f29a38c39e4d5426cc9d11cf657c0666401b84f18654ccfadf583cdf96f7 laundry-3-partial-seed4055.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 2a2cc2afe25a07035c935f12a8c17ac7913996b038daad94596c2f32ef33a525 laundry-3-partial-seed4056.jsonl (episode): grasp +30, observe +64, set apart 3 grasp / 2 observation
  - log sha256 809b7bf25ca2ec5554c751639ea872ff2978ee71a7e7b935fbc068cd0eb0db54 laundry-3-partial-seed4057.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 eb935a0ba79a769f824194d9780c0c8006a88729b2144625f6975e37a81ca1f6 laundry-3-partial-seed4058.jsonl (episode): grasp +34, observe +70, set apart 1 grasp / 0 observation
  - log sha256 5d4100a82b68e86c92d22ba9eba24cf3465fb0866abf228957f619ab09ccedd9 laundry-3-partial-seed4059.jsonl (episode): grasp +31, observe +64, set apart 1 grasp / 0 observation
  - log sha256 e411f7a7054fd2d2512270de80a91cef46367bd59d6e25b6781cf429cfab260e laundry-3-partial-seed4060.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 472c3a49d6ea5b46444524057bbb3fe2314d8e96c9543849fe0004e037a49207 laundry-3-partial-seed4061.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 66a1c5e4b947daa958765470968b31438723a104de40b278c20ecfdf02213263 laundry-3-partial-seed4062.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 99550dd970a76bb689097b7f0a1f5e4f0b91ea77286962ac1fb9563957302a17 laundry-3-partial-seed4063.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 99c03da5a3cbc6a1f6f1af31e506f8b9cf012f173c70f03d1dceb3bd58b637be laundry-3-partial-seed4064.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 d73e13a99f54c0855e79bd4f5bf44621b7aa8b84a924f4afbe36932fe697d8ac laundry-3-partial-seed4065.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 bba7d7fcd1c6f9ac976f906cf0f0f0eaf68d0f8f99674ffbc5847d3920f24bf3 laundry-3-partial-seed4066.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 841bd45d181d8d88db16f3dc5bfcd660c379f69645e169f71be623e8d69f274b laundry-3-partial-seed4067.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 910ebd9f9a9968978fa9badbdab46060667a35fe14a3d85203d546c1452c0264 laundry-3-partial-seed4068.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 2c2c21a2c4f3500ebe6729bbb27f2ce8b5149947004780eeadb415e065c9d444 laundry-3-partial-seed4069.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 c4762cc888cd18936da54729f61bad406f7492741d9353d39b5cd19e9eeef1bd laundry-3-partial-seed4070.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 5b41a2fdb2e5b06d59788a23d4764e75eea8c5f8eebf856c46082e9e26c6b2af laundry-3-partial-seed4071.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 aef1e5ec2f349b4eef92f4857aeb617d47e8354423cea61a50ac64ba4169a34c laundry-3-partial-seed4072.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 7aa8992e6520e4871a370f1ebb05ca10a5b2c4ca1d139b0c0bac7dc0ce3cc55a laundry-3-partial-seed4073.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 45e29fe661784950061d0a715ec1eeda8a8f629fd6ceae95fa6714e9625ff162 laundry-3-partial-seed4074.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 ff0c6daa317e4c14dda9a1ec8f6aa923cd8b4237ef41e1baa6f8d700d1efc429 laundry-3-partial-seed4075.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 382063ff334a03d35cafede2b904a8641cca95e524cda535e47ff09d8cd62786 laundry-3-partial-seed4076.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 34b59e92b355360b95c48b95f50a6755f7984e5752395587558bf9c45a1f9175 laundry-3-partial-seed4077.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 a75df1e13a89b8c85f3ea06a747d06ab68b6636d1ac5192e4c4e1d9f3a49e153 laundry-3-partial-seed4078.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 437bf7d6ae358b7d1d1aaef5fb41efbf132b23242301015b2b5d3190e548ed34 laundry-3-partial-seed4079.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 b4e9143c4f30bff0e6c77b351ada64704bc6558e5db55df22998a21eef414d5a laundry-3-partial-seed4080.jsonl (episode): grasp +24, observe +52, set apart 2 grasp / 0 observation
  - log sha256 5e3e39f080d06436b2a71f85e5ed7dd350201d14320cf8bf69b144c2b4e88fc4 laundry-3-partial-seed4081.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 53d92455ba592633384cf056be10381872ba703f75a6debe345d69507c6a34ec laundry-3-partial-seed4082.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 86dd418b5bb7f491116f6b576a651cfaae96800b8fc66c56cb50ce9adc503851 laundry-3-partial-seed4083.jsonl (episode): grasp +16, observe +34, set apart 1 grasp / 0 observation
  - log sha256 5926aa1527497bbea49ef87fededc41e093edb95947bd4ea04afe3cd5f5caa13 laundry-3-partial-seed4084.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 654e0537b9c8ceddb26d4e91bea3a6528f9ae7b60de14d880787e944a87c7dc6 laundry-3-partial-seed4085.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 5a8927dce0265b26dba3593408998a92800c1536f54441db50a5b4c51ea22293 laundry-3-partial-seed4086.jsonl (episode): grasp +38, observe +80, set apart 3 grasp / 2 observation
  - log sha256 632f77157e3177d7f40dc1943e2f23c9e4ad41f7aa3593b5776a0c13768a3722 laundry-3-partial-seed4087.jsonl (episode): grasp +5, observe +14, set apart 3 grasp / 2 observation
  - log sha256 7654cbcdd9cdda8080b9e98c166e2ccf8ed427477c90ea627e2baa904362584d laundry-3-partial-seed4088.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 1f6a2481cbc2526da0b3acc2baa0cac251044507522790794365af8ecfe2cc6b laundry-3-partial-seed4089.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 54304c345e80781bd23cdcee00e5e2d060b3e98bb4afc316cc179ca1df720edc laundry-3-partial-seed4090.jsonl (episode): grasp +28, observe +58, set apart 1 grasp / 0 observation
  - log sha256 6e09a02df817cbd8eb55c7a0a8e2c7de1604ec0b79e50fa36689275cdcf44f1f laundry-3-partial-seed4091.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 4de061c124bfb08b308f2ee87e429f6eb2f41e8ed23052245fa5e33c7fcf331d laundry-3-partial-seed4092.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 8db9782209ed18813ef1a4097111a6f49be19ae6bf37614130b22f6c4203dfbb laundry-3-partial-seed4093.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 fe1336d78dc8412b41a4b7e0376141b5b90244b6ce90864cff37dca5906b1267 laundry-3-partial-seed4094.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 cc7b77969d164782414cd82ffa866a425760fcfe0d2ab6b73a49956b8b4cd8ab laundry-3-partial-seed4095.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 82e6a058a70cb1e75eaf9a3cd7f0ed0ad80825ed642dd6c5ad79353ae05660ad laundry-3-partial-seed4096.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 e9d62e08e0b099e9872c1a5dae5a79f9cf1127ac266886ae2fbca15e9129701b laundry-3-partial-seed4097.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 9dc8fd194b1932b4dc47bcdefdd3973b4fc32baeb49a9f1f6f28a5d410e5a6fc laundry-3-partial-seed4098.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 421f0a027ecaaefdf574d598e22ac41165f6bf99cf79a172085cab6605e69f54 laundry-3-partial-seed4099.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 b61c8879f1882ec3202a2dc4f1de39438c83ec3611059bc1970c3eaf9e5bf878 laundry-3-partial-seed4100.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 aeb382645665067d6c95ed1b54c72e2fecc66febf36c2251f51142462da8cef0 laundry-3-partial-mdp-seed4001.jsonl (episode): grasp +3, observe +6, set apart 0 grasp / 0 observation
  - log sha256 ff439c7e28347f2bc35d4838b9689f59705c3df031c1c58a519713d2ad9b7eef laundry-3-partial-mdp-seed4002.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 80e5f6a4689f65869ec6fe6209a608c44faeea4c28b9151df8e48cb4800c62fc laundry-3-partial-mdp-seed4003.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 a9397c56afd9a3ff3f93bed3073dec7ff404fee08561025aab3170a8236dc4aa laundry-3-partial-mdp-seed4004.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 f5dbf48556d007a26042c84e1a9fda1365e0d1c3f9828f6dc0f9497256c71af4 laundry-3-partial-mdp-seed4005.jsonl (episode): grasp +3, observe +6, set apart 0 grasp / 0 observation
  - log sha256 3ad10d351b07b69c4eca8f165d00f0721e5e0db15c776b2afdf70642f4a57a27 laundry-3-partial-mdp-seed4006.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 3186fe676977e8af7fddb7bc6a635543646630af901171f08b6175de9098685a laundry-3-partial-mdp-seed4007.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 3f9f8585a8d297c5805510fc821caa540101c37baee2d1f9b8f2f02ea212395b laundry-3-partial-mdp-seed4008.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 a28f5176c049c71cebb3decff01f1082b860312289df86b7b23073e89f9751b1 laundry-3-partial-mdp-seed4009.jsonl (episode): grasp +10, observe +20, set apart 0 grasp / 0 observation
  - log sha256 5dc0e0a823c25bd78da06ed8cab3c4cdfd7a8e6d52799005558dcd5d10ceed62 laundry-3-partial-mdp-seed4010.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 d15a3a16f7c05d6d579119965cb96bb8e6d6f7450920158d15e32ec2262c40da laundry-3-partial-mdp-seed4011.jsonl (episode): grasp +9, observe +22, set apart 2 grasp / 0 observation
  - log sha256 324b6db8d3c7f2b52b018525bcc87b28b1c81f84301e2a19d0e568640b722e9f laundry-3-partial-mdp-seed4012.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 f4080ccf6cc5eef92a2d2d1ab685684bf807da398304378cc4932e0022f11ae3 laundry-3-partial-mdp-seed4013.jsonl (episode): grasp +6, observe +12, set apart 0 grasp / 0 observation
  - log sha256 fa2982ead44f9fe5f19bfe30589ac974d6cd0de81aceea686110a31e3afb0bc3 laundry-3-partial-mdp-seed4014.jsonl (episode): grasp +7, observe +18, set apart 2 grasp / 0 observation
  - log sha256 cccca057b17b24282288d835e722af4d80d11098b232fdb0083f7ced17cb165d laundry-3-partial-mdp-seed4015.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 00ce857a50a4986d0c600e766dd6f20f19a1974d554ed3d1861df677212e30a6 laundry-3-partial-mdp-seed4016.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 97c2ca2973afaff5a857e598effc6d01613aba8b686567786c61b630ff6d5b83 laundry-3-partial-mdp-seed4017.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 23befefea16e46a37809505fbea17ce8330946117a32c7cea0d41011ce60eb0d laundry-3-partial-mdp-seed4018.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 b85cb4ee1f6de3000ef43732f177dd8b6a7fd76257b64ce449e20b0fffc2dd11 laundry-3-partial-mdp-seed4019.jsonl (episode): grasp +1, observe +6, set apart 3 grasp / 2 observation
  - log sha256 123410bd72aba2f5102ba77e86af12c7d6e725fadb3005aeb1e8725f7939e427 laundry-3-partial-mdp-seed4020.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 34410b5e246a391b72f4bc7884e71a9dd4927313ac1865091b6449834a647f1b laundry-3-partial-mdp-seed4021.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 280ece93df9a049586f3c2b88780783d2064c63eb4c2bc46a22637b00e6b463a laundry-3-partial-mdp-seed4022.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 3cfe3836d0c54c96db7e0ce256cf3999d325afeb00bd136aa6b29184add5b734 laundry-3-partial-mdp-seed4023.jsonl (episode): grasp +3, observe +6, set apart 3 grasp / 6 observation
  - log sha256 c1690c3eeedaa0e662795679ab43bf6a6deb84d738cbe33cf9e1757667a32c0e laundry-3-partial-mdp-seed4024.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 2c4524799823f7f492f0ce2a8454a0cdd49ac6ffb33c4e591ceda39475add4d2 laundry-3-partial-mdp-seed4025.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 01a3eff6175cecf3491d4e47d9521848ac0c9f57caab54c8ced8c7f233324c35 laundry-3-partial-mdp-seed4026.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 0ead3ef035694d71732fb98088532d810391d63b3ccd0015498004c4168559b6 laundry-3-partial-mdp-seed4027.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 f41313da4e489a1785ba098232615de5bed64e09d364386528bdf5702edc3f94 laundry-3-partial-mdp-seed4028.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 867c00eb0ae9ebe4a064fd798f0a0dab54c50898e4b41991124b9fafefa59bfc laundry-3-partial-mdp-seed4029.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 ee60170b62c9bb9344af21acae57bb1c7f66e62ab85aca1f5890f14506ee84bc laundry-3-partial-mdp-seed4030.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 ab487351e5809f80cddd7785ef19424bcd88a537f46b8077f9bcfe435c4f63b1 laundry-3-partial-mdp-seed4031.jsonl (episode): grasp +6, observe +16, set apart 2 grasp / 0 observation
  - log sha256 8f9d8d1d53df1cf7d542751f906d065393759ffc42acc267a7f34a091a61f00b laundry-3-partial-mdp-seed4032.jsonl (episode): grasp +7, observe +14, set apart 0 grasp / 0 observation
  - log sha256 e2c0399ac1651e6f35d21739f05902dec4e553c425483b27419c398165b109e1 laundry-3-partial-mdp-seed4033.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 10d85cf4119e6a3e1b797c24cd5f2fe874f1628ac413a85ac20535016cee01bf laundry-3-partial-mdp-seed4034.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 cb1f7cacfb589c7e84184d7d077ab1ac581dd227dcb772ee0b0c28fd80593fb6 laundry-3-partial-mdp-seed4035.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 e793606890f15530ed1fe40f5c23797d85c4634fce22cbee4ae787c9103dab5e laundry-3-partial-mdp-seed4036.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 53ebb018beddb12e0ce63cca7265b4470a8653a4cb612fe0c9a886936a0a0f4f laundry-3-partial-mdp-seed4037.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 815066ed17cf4bb632480129e77812cce9722f64508d5614af31ceb140f4236d laundry-3-partial-mdp-seed4038.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 5388387b8ce37eef3fbfb3b017939d4ef19e117a98693d62b55cb2e9ec25ec4e laundry-3-partial-mdp-seed4039.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 894dc06175dff46c4babb19f0b6ec059472a80b31d9c83c4ed1d62b9639f6fd0 laundry-3-partial-mdp-seed4040.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 7583923be562acaeb36b1ee39a68b1703f235d61abbcf7dccef7ab091fe7fb5f laundry-3-partial-mdp-seed4041.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 0a808ac044ce67cc0d4e0384b7d8b66d6f8842c8ce68681a64b95fd22fa12b70 laundry-3-partial-mdp-seed4042.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 7d177137317b3798e84fa3110c6293d30c346dd411556ade2789f0f69e3a8978 laundry-3-partial-mdp-seed4043.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 0d9241747e1c0267f8d14cff95f28719612ae89381cc37d8fcf686e7a609c4c2 laundry-3-partial-mdp-seed4044.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 df3c88ae701130f8e277173d61c86baf5c68eaac9002f2016beef926ab042d4f laundry-3-partial-mdp-seed4045.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 2d39ac8b50be22343345839a928bf043a5755c0183d43ee2a617987639e92c71 laundry-3-partial-mdp-seed4046.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 1384edf83571d99ddf7c92a26acb6fbb7e8a3675ee0c38931c13145cba764f02 laundry-3-partial-mdp-seed4047.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 64e92aae7225034ffcc2cb315be16796be8b523394792dbb40e0e626a2615a92 laundry-3-partial-mdp-seed4048.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 8b8a373f59558059b3ff42d65b40d87b7e50cf38b7ab094b819e872c0bcd3848 laundry-3-partial-mdp-seed4049.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 81c133f2303e7c483de42dfec7f61524b251f56dc20502e5bad266d87863ae99 laundry-3-partial-mdp-seed4050.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 784767b9aa2f112f1f09dd85d79c5b78dd90badcf5e6347befa5919d8db8e0aa laundry-3-partial-mdp-seed4051.jsonl (episode): grasp +2, observe +6, set apart 1 grasp / 0 observation
  - log sha256 cc8ae99a26206e22b72e49ee444f84d9f7bf80bdcb2544cc58609d01a8f6ec89 laundry-3-partial-mdp-seed4052.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 e1c00c015614289c1c5e6f6884224216082609f332bada03569d635c70fbdd7c laundry-3-partial-mdp-seed4053.jsonl (episode): grasp +7, observe +14, set apart 0 grasp / 0 observation
  - log sha256 bf5d6d02d21270157109bfa420d23d4fcf2b3af9ad6d717fd4be74daf0447665 laundry-3-partial-mdp-seed4054.jsonl (episode): grasp +14, observe +28, set apart 0 grasp / 0 observation
  - log sha256 d6c41ded7153e473ade1aaae72bf4231b53728d4d72d2cc8047f15c8b8a5130a laundry-3-partial-mdp-seed4055.jsonl (episode): grasp +3, observe +6, set apart 0 grasp / 0 observation
  - log sha256 5fd3decb9cd2606278958a3911fdd117cd4620e8b6753192e0d26499a3f0e125 laundry-3-partial-mdp-seed4056.jsonl (episode): grasp +4, observe +4, set apart 3 grasp / 10 observation
  - log sha256 54c952062a2945aee393fb57176bdff9edd35c9ca4959f4850628cf3ea77d476 laundry-3-partial-mdp-seed4057.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 b005365af9fc09945aa71f3ecc129f6b3ba87be890dcf9dbf0fc3f1275357555 laundry-3-partial-mdp-seed4058.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 e4886a5f783538b099e19fb27aa65d38208bf4ca58e36a0940ad93d948b1970f laundry-3-partial-mdp-seed4059.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 37e569e5a181d1e971c132ac37ef0fd1c16b4ab63400259f6f712fa48e26c57c laundry-3-partial-mdp-seed4060.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 b2b87e1f3800fb347948c35b53d074538f6bc8d03c6c81c5a49490dfe9744e76 laundry-3-partial-mdp-seed4061.jsonl (episode): grasp +33, observe +68, set apart 1 grasp / 0 observation
  - log sha256 8e7df478104fe5a7ac6510a31e208ee170814f1ff33e9bca0b83f8e75e9c5ffe laundry-3-partial-mdp-seed4062.jsonl (episode): grasp +2, observe +8, set apart 2 grasp / 0 observation
  - log sha256 e9344e55789adeaa3891c2a8a55109b6b62ca33cc805d83bfb9a0d7c94cced61 laundry-3-partial-mdp-seed4063.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 70a1e28a69dcd761bdc61bfc18104e136c362fe8f31bb76ffb907c543dec93de laundry-3-partial-mdp-seed4064.jsonl (episode): grasp +12, observe +24, set apart 0 grasp / 0 observation
  - log sha256 f1cd5c3523fe76547a6fd1d47c4abdcd954ceaaf41e9ce6c8cf02cb4a625bd41 laundry-3-partial-mdp-seed4065.jsonl (episode): grasp +24, observe +50, set apart 1 grasp / 0 observation
  - log sha256 37345bf60c8f6eb0de8a8c50509afce3c86e69f2a2eb0998af519c32cf2c136f laundry-3-partial-mdp-seed4066.jsonl (episode): grasp +3, observe +10, set apart 2 grasp / 0 observation
  - log sha256 18e31d6b0f4516330b854bc2e22202fc9f248954d0d8a72009bf0a8bfeaf2065 laundry-3-partial-mdp-seed4067.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 94954ce61db34f27f603263081a6ffdfef6a314c3042e2cdd03a33bb80cecf86 laundry-3-partial-mdp-seed4068.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 605bf646720c82e3f4b0a4a936d0498b1731156871f94e60a4d9418bf70c2219 laundry-3-partial-mdp-seed4069.jsonl (episode): grasp +4, observe +8, set apart 3 grasp / 6 observation
  - log sha256 b6928979ed9d43c818072ee81714839aa10b83b98d0ce5dc7e129fa3cfffd6b0 laundry-3-partial-mdp-seed4070.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 c8c2ae7de1a451d7942aff154ecb63d3929846122221f524145fae51ffa19a9c laundry-3-partial-mdp-seed4071.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 008e7b04dbebcce2224b19adf48c6c0552164e57200c68452ef852cb3eff7811 laundry-3-partial-mdp-seed4072.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 23fda827f8acca1c86606f8633ea55a83b16ee585e92e743d29bd6bd41b20161 laundry-3-partial-mdp-seed4073.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 2d3bcbf402fcbbd9b5c29519177fb42cc9f51cf26be76dd864eb01d29e67b1a3 laundry-3-partial-mdp-seed4074.jsonl (episode): grasp +9, observe +22, set apart 2 grasp / 0 observation
  - log sha256 8124ed6aa5ccd545e92003545770f5690eaea7843c008f05d082e3ca9913007e laundry-3-partial-mdp-seed4075.jsonl (episode): grasp +3, observe +6, set apart 0 grasp / 0 observation
  - log sha256 86fd614c4b93b792dbeb6925d2343de3faef5a050c80f8c822726aac32625823 laundry-3-partial-mdp-seed4076.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 a053c1a69af608440e895b8bd78a5e09451de0389b85d8f4fb0031f2feac3292 laundry-3-partial-mdp-seed4077.jsonl (episode): grasp +5, observe +14, set apart 2 grasp / 0 observation
  - log sha256 50d2f43fbae28577aa8330d8cfc266639508e79b32ec5ecd1d34b4d57bee20b3 laundry-3-partial-mdp-seed4078.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 e7f835b7c2341ce17075d039f3be3b0da7ed577a6341d79bd13d24f58b9579a4 laundry-3-partial-mdp-seed4079.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 31f3b196a0a0f509536341aec9923a0a7bc58cc25587a14cc0978332eb216dc5 laundry-3-partial-mdp-seed4080.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 f19c97bc9cbdea1b3cefb6d8f82f3c5344e9f1771f706ff8e230bd8e7527f9db laundry-3-partial-mdp-seed4081.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 4eb405848682168469cc4585192622fec58c0809b58f6a263331ee18a9989719 laundry-3-partial-mdp-seed4082.jsonl (episode): grasp +4, observe +12, set apart 2 grasp / 0 observation
  - log sha256 59e359bc9c8fd16d176b7c04bfa13d1ea4927191d14a17b8d56964e140e94e51 laundry-3-partial-mdp-seed4083.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 42eefb04345956702882fc19093911f97372ea7eb985b163d07da6adc15cad64 laundry-3-partial-mdp-seed4084.jsonl (episode): grasp +3, observe +6, set apart 0 grasp / 0 observation
  - log sha256 aa5f8825c416466807aa1ab5fc8de2adcc3cbf0db48389dbdf724dcbdffcfa5e laundry-3-partial-mdp-seed4085.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 5e1c70f4431253da2af8f3e4043157efe6efe377167ac14ab8e0ccf89f94122d laundry-3-partial-mdp-seed4086.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 19e5e677c7ced33d2779ff99d2f22e61319feaeeccb5d2b94328bf880e622d62 laundry-3-partial-mdp-seed4087.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 44a8a67f4dfbb82671892e54d3c460c76757d3e734b4cb733643d9cd7f4b6638 laundry-3-partial-mdp-seed4088.jsonl (episode): grasp +8, observe +20, set apart 2 grasp / 0 observation
  - log sha256 15d84d94330d1983fe8777fae4cb9d0c870ddd6ae2243ad2ff123078051209ca laundry-3-partial-mdp-seed4089.jsonl (episode): grasp +3, observe +6, set apart 0 grasp / 0 observation
  - log sha256 36e945bbe434531981c735f590bb63d433d1c0ef17b6bfb26b4c3504935c72e5 laundry-3-partial-mdp-seed4090.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 c1897a1cd1070616be6d988c9e6c950b0cb2e1669b5866220e4ffa7431bc0ab9 laundry-3-partial-mdp-seed4091.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 3def540796093d44d957be3bd18b69537a95d6b7738f740b1386ce43be22facb laundry-3-partial-mdp-seed4092.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 2f11a0019022f5c01e6086630ea55c034380d75da4b73c6a83b1f1370f121f90 laundry-3-partial-mdp-seed4093.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 15aac3d511364a1e0876ec45c90fda92c2c3fe92177f4f291b2c795b9238a95a laundry-3-partial-mdp-seed4094.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 c7aed4f58da2a78cb209d9530c2a632a96f60d7ca689e11fe747f7c3392f2561 laundry-3-partial-mdp-seed4095.jsonl (episode): grasp +2, observe +8, set apart 2 grasp / 0 observation
  - log sha256 62b52fb75084c9510e6e33665a8c243af80e0134ff3a3f502a757989d1c8fb05 laundry-3-partial-mdp-seed4096.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 c4a42317230e985ee0d2c3bb1061cd1e75328c47d14887c541dafc85e3a6f13e laundry-3-partial-mdp-seed4097.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 1098751e5bdfc6ed46034383f2640fc76c59c67070bc30d199d249be3438fecd laundry-3-partial-mdp-seed4098.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 9366f5f44790447bc723634ba9f9119a8bca128fa2d39c4b143d83d067936ecd laundry-3-partial-mdp-seed4099.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 146c97406123f7fc3c4fce057fcdf40128f0310f6df734924ac1694537e63280 laundry-3-partial-mdp-seed4100.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 28260ca922ad2d87e455c634e3ce76e41a5406d45ca490efac36bdef2ff70d14 laundry-3-total-seed4001.jsonl (episode): grasp +7, observe +14, set apart 0 grasp / 0 observation
  - log sha256 12872c5cfb255d2be6ee6420669bb97e9f40fbb1f77ba69abf284658c46ab463 laundry-3-total-seed4002.jsonl (episode): grasp +6, observe +12, set apart 0 grasp / 0 observation
  - log sha256 8471fcd89d4217eb6d524139eaa693a7a65a17c7e2fad567611ee5972fbc3c8b laundry-3-total-seed4003.jsonl (episode): grasp +6, observe +12, set apart 0 grasp / 0 observation
  - log sha256 88a7216cf521dbd3617dd428caa375553417fa9c83a072b6744217e0f91d4133 laundry-3-total-seed4004.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 53dbe204d08772146d3d63cd5e319f42bc9a6bfd8c1ec1bf9d14f0bfef946e60 laundry-3-total-seed4005.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 74eea8b22a73b54f183f5e0a79cc7f963f6ee481fb75448740f476666072050e laundry-3-total-seed4006.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 ca56e2a8138e520ca2019dde46e1e8f6c4e36eb4d60d20bfbfaa192ce8da7fb3 laundry-3-total-seed4007.jsonl (episode): grasp +22, observe +46, set apart 1 grasp / 0 observation
  - log sha256 5dfcc61186e55a61e21acdff872dfdfad14b84f33d1c40607109037f1c403920 laundry-3-total-seed4008.jsonl (episode): grasp +33, observe +68, set apart 1 grasp / 0 observation
  - log sha256 49bfe522d72a0d36dba17e028ce8a7110fb002556ef727a971a88b2a1a3e5275 laundry-3-total-seed4009.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 f340d761ccf3511166ef451aae3709e278a873d6dd8af4b11d6d5e9483657113 laundry-3-total-seed4010.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 b3de6518add55897da6f234966badb75d72f2c3349efc3a6c2df6a31f78b43de laundry-3-total-seed4011.jsonl (episode): grasp +7, observe +14, set apart 0 grasp / 0 observation
  - log sha256 d1cf9de67ab62b082f71b5d0b859f7b67c32ed4a05aa5be80169fce838922596 laundry-3-total-seed4012.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 4b946faa6d2d1f30d405cedd83c8bab6a0581e30638c5dd7e6fcc2aa4f1120ef laundry-3-total-seed4013.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 c8e38b678ed598df2dbf09b6450061dcf5ea18816ed094e1927e65528280748d laundry-3-total-seed4014.jsonl (episode): grasp +13, observe +30, set apart 2 grasp / 0 observation
  - log sha256 a3edf1a449f8fe3d5d90310fc68832f241d0004d0435d6e1eed8230918c120ae laundry-3-total-seed4015.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 50c64dc9017e71b9fb37618587157f0ff4104220c20b6f9e2289f2c0acf6c388 laundry-3-total-seed4016.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 def05e1c890274c5f845c6e18b56ba3e0f6381bfb17d0708ad70649cadc53219 laundry-3-total-seed4017.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 05d58b9c1d166af6ee4bc454d8b43430bcdf6fd781d29d6cd40d591e6ecf8562 laundry-3-total-seed4018.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 18b035780c6c9c418f68b8279253c04c1c8b27d1bc5b8a5a96a00a980a07569d laundry-3-total-seed4019.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 e49ec42afe185e6f555eba7201ce7ebf9e3b054d4cb8e4e40f4a63b7fcc9bcfb laundry-3-total-seed4020.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 afaf6e87194249f4186a553a76aa7ad4b81f401c63d48cd90afec0894ac9c20f laundry-3-total-seed4021.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 fef021840ca4a7cd9caa712e79dcb8550693d627c9a28d694853ab613fd3dc84 laundry-3-total-seed4022.jsonl (episode): grasp +29, observe +60, set apart 1 grasp / 0 observation
  - log sha256 6272066c8cbc8eda99a87e3c0ff1b81681436b0cf7c4e84ffd7301dee4312df7 laundry-3-total-seed4023.jsonl (episode): grasp +22, observe +46, set apart 1 grasp / 0 observation
  - log sha256 9e34a2a3e4a0607dd17af59761d52dd9084d662f2856403f83f4f2e7b1d4272a laundry-3-total-seed4024.jsonl (episode): grasp +8, observe +16, set apart 0 grasp / 0 observation
  - log sha256 1a0ab4ee6ec6f9d693c8804c9651dbc14a7c00e24693280ad225bcb0da73b1ac laundry-3-total-seed4025.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 8a99230f4db2dbb207f490381fbd70ae07d80c5480970d0001b771d962ab8704 laundry-3-total-seed4026.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 d376e1e6c80b8d5f3c8bae6c98d1364fa6c81480322230caa83bb35f9549fa2a laundry-3-total-seed4027.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 f42b7ad877c8c1c8117af949838f412185c234cb829e5e847e095e521da032ef laundry-3-total-seed4028.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 6ffc42f729b2a9434a6135d290c9eadafee458e1dd30faa2f0a261356261da70 laundry-3-total-seed4029.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 eb84c3f52b5bc803d1938985e578602791a0ffc068d161fdb3cb11c52a786b95 laundry-3-total-seed4030.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 d9fb22a3a0c6cb1b238a8433ca6a914f15f14f6d2cd49f2d8fe3917cf2c77a8e laundry-3-total-seed4031.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 43c1a0f9f35e181369ca986617c89fbd622694e67471848ae3ec24da12c61b3c laundry-3-total-seed4032.jsonl (episode): grasp +37, observe +76, set apart 1 grasp / 0 observation
  - log sha256 d8178200980dc183714c236e53d03028e60d71b1a7495a455c09b800be5d8034 laundry-3-total-seed4033.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 e05069be400ff8612b18b6438c4af8a368d44418d0087b79e0728d0ee57dd291 laundry-3-total-seed4034.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 6dbd039bb474e39f9077710d170ccdf24cefa05cf14ff9e88331a71ad5ed5060 laundry-3-total-seed4035.jsonl (episode): grasp +7, observe +14, set apart 0 grasp / 0 observation
  - log sha256 5700359616974d5509970d6b38c61a8c09ebed47e597745230ba8d1ffef7158b laundry-3-total-seed4036.jsonl (episode): grasp +25, observe +52, set apart 1 grasp / 0 observation
  - log sha256 cda1f9ba2b32e0468ec6090c6954fb423c039c366e325b8bfb09322500152a51 laundry-3-total-seed4037.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 dd99493629dcb6c91a6af659d132a18259ae2f43794560532bcaf5fad0a3ce75 laundry-3-total-seed4038.jsonl (episode): grasp +16, observe +34, set apart 1 grasp / 0 observation
  - log sha256 e2e70c88c5b3a2553d2e96266551859f51248164efdc339a90b1b323d6e65475 laundry-3-total-seed4039.jsonl (episode): grasp +6, observe +16, set apart 2 grasp / 0 observation
  - log sha256 9892364976ee4c937e31ae2991a4fb36e0ea2f1517ac99157e8c0bee5436f203 laundry-3-total-seed4040.jsonl (episode): grasp +5, observe +10, set apart 0 grasp / 0 observation
  - log sha256 3b00cf248409266b58e099ab7e3332c196b393ed8f79187b9ec66d72c64ef5c5 laundry-3-total-seed4041.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 cac50ac6a6e28feee92b4671b776d36e8783e8b44f9c5f38cc0d595a0b4ec03d laundry-3-total-seed4042.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 ed1467719adec401f9f5600acc8f7498d70c3556929392092e73a17ba803ce85 laundry-3-total-seed4043.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 05fc68db4c489551d8a9d4f21d401857fcd4d41b085dea52988077b83adaef29 laundry-3-total-seed4044.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 56cb2929aedfb4bc765cb8736e5975f31036437f53d0b24335e41f280758562a laundry-3-total-seed4045.jsonl (episode): grasp +3, observe +8, set apart 1 grasp / 0 observation
  - log sha256 a2aa7bb0624e1ccae0c1a09d770547d66a1183dbab0f16120454559e0ce8bf27 laundry-3-total-seed4046.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 c46cd0ed4d00d57858d8e0c8f0fefa3d75721a7a766dca7f0fccffa2b55a22ba laundry-3-total-seed4047.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 eb8980aeefda40947ae87c132df61bf88a4973c7ee907c34a78cc1753e545a2f laundry-3-total-seed4048.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 0d9505ecb7e397903dd151789e22313878d88a4aa7b102f83c39b8da87a5fe26 laundry-3-total-seed4049.jsonl (episode): grasp +7, observe +14, set apart 0 grasp / 0 observation
  - log sha256 f07ba10d47f14769f1e2e7e2c28a789f58eb433d2cf6a5d861bca305d6106d31 laundry-3-total-seed4050.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 93f454a0308dbf64e7037316210d7088de16d773d55a9a2741920ee06d2bca08 laundry-3-total-seed4051.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 8da6b6f74dcc5ea8854e0a9b80bdd24698e2c23f3034092a5db0b9938087f64b laundry-3-total-seed4052.jsonl (episode): grasp +0, observe +0, set apart 2 grasp / 4 observation
  - log sha256 a963aa2b1fce57f4d0ccbcc2da77192dabc53553b38db7703181bb6c548210ae laundry-3-total-seed4053.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 e4b4cb9d5b337e1b134998e55eed9bd85eb4574bfc55d2f03f11bbf7e105373c laundry-3-total-seed4054.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 141a7cc05a08eb55b73f651294b15d318fdf2f65942b75b6bc3b6fa10bf6f04c laundry-3-total-seed4055.jsonl (episode): grasp +31, observe +64, set apart 1 grasp / 0 observation
  - log sha256 b66a2100cad7ec7aa0ec99bf8f85a90fc15d5573d3d84f8787f7f00105c2ab37 laundry-3-total-seed4056.jsonl (episode): grasp +12, observe +28, set apart 2 grasp / 0 observation
  - log sha256 c375f0c061af31ac4462cd1c7666fa8af5095843c67905425332d4952bc98dee laundry-3-total-seed4057.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 e020ab812ec381625fe606aeafbca7a913eee30b3933c2f506b289ad1a8b6b53 laundry-3-total-seed4058.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 79853cafeae67e84400e111b88189a601934f9e5d5f57ce3d466b928f1ee2601 laundry-3-total-seed4059.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 0022375f81118fcc3199f9103c9b224dcf6645c14e7462b1264b82006b33e503 laundry-3-total-seed4060.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 71749b1b0f6f7aa791d816550f86db79cc3708f90f22828c6b1644b151c52e8e laundry-3-total-seed4061.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 7ad146a660f6b0a89af505edfeadcfd91074ccee02b10e09ac1a1c8cb8a5b102 laundry-3-total-seed4062.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 e8b63e5b7169dad96190b147fbd2e69d01905dc6257cb7012b19f473f7cb6eeb laundry-3-total-seed4063.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 ca1f1ff7ca4dab15349b0bfef32de05d8931c4271255d5540ee4f6fba386b380 laundry-3-total-seed4064.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 7b3d9da78fdce09def68c9d40c9294b9d449baba32c607f608434f57c7aa96a6 laundry-3-total-seed4065.jsonl (episode): grasp +27, observe +56, set apart 1 grasp / 0 observation
  - log sha256 edbfb99beb5b1ed7605573959e9a1893cbd0ac305981cc4ddac5043ff8bb479a laundry-3-total-seed4066.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 f9dcf7dc19fa25359f1e900bfaedd64286a8f5b940700f48306cee5826581626 laundry-3-total-seed4067.jsonl (episode): grasp +13, observe +30, set apart 2 grasp / 0 observation
  - log sha256 18e0b1da39a8f0667a2b038f562b9cb524cac3392ca67aa3fb3cfba038ae4951 laundry-3-total-seed4068.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 198e2d10936b428a667d4618764acd24e1278d0bc5022d19dd19204f1273e427 laundry-3-total-seed4069.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 fe11fd021e7830e069ef90075df1601033cc7cd25cdd21a00795157909eddb1e laundry-3-total-seed4070.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 5c4bfea1ccac860fd0ac681b932c5e300e685cf585978c055544a662b0e21cba laundry-3-total-seed4071.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 c8c3e17cf6151705c02a3bc94773cf04ee9c2c1b59c20dde63a916cebd6d7380 laundry-3-total-seed4072.jsonl (episode): grasp +5, observe +10, set apart 0 grasp / 0 observation
  - log sha256 8af61c7cee18259b35e682c5e57b0d2d1d15af30dfda4b14b6eace6537e70157 laundry-3-total-seed4073.jsonl (episode): grasp +20, observe +42, set apart 1 grasp / 0 observation
  - log sha256 d46b2c9b0db87b7a694911e89360640af9ae3b6cb42aecbfb626f0b222ada0a0 laundry-3-total-seed4074.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 f81b6db7629a929ba0a0e89831d230420dd6295040be32865cd8ba65db974424 laundry-3-total-seed4075.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 ef000084a35c2923b68deb274d0d97fa86dd1c9f7c11f6229fc3280f5ffb0fb9 laundry-3-total-seed4076.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 3ad194466db0cc165e1ebda345c22eeb3a3a139b8b0641c9d57c02418dc438b4 laundry-3-total-seed4077.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 a8e2cdc4795312522dba641caa8770c9f2762d563d8c24ef7d60a8dca6ce76f4 laundry-3-total-seed4078.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 77a86ed811f3f2b8a8e554f2672d3162f7d7a67a7d49c526898ab5a89c4a0b1f laundry-3-total-seed4079.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 a30b85b80f58068cdd5a275c7089d8431800c28c7b97e879731093a5e9032be5 laundry-3-total-seed4080.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 4ddce426051e61eba5815ddd8a2a10704798a0445b75e93436bd8c3ca1da6486 laundry-3-total-seed4081.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 150f3b1db51b532419f138a0fb87fa7b14b0e79b8654039fd68d9bbb411a02b4 laundry-3-total-seed4082.jsonl (episode): grasp +7, observe +14, set apart 0 grasp / 0 observation
  - log sha256 efc4ab13574567ae15d24e0487b8abbf94dac17f80ec0d01b223953104647de2 laundry-3-total-seed4083.jsonl (episode): grasp +15, observe +34, set apart 2 grasp / 0 observation
  - log sha256 b70f0a0cb70f0e04f892d3b462a2cf594f01fa0ef32c8902364104e1ffde749e laundry-3-total-seed4084.jsonl (episode): grasp +39, observe +82, set apart 2 grasp / 0 observation
  - log sha256 d273be1d461e409e57661a15c7c469c4fc60cfe5f1d857198921734530cd7119 laundry-3-total-seed4085.jsonl (episode): grasp +5, observe +10, set apart 0 grasp / 0 observation
  - log sha256 a5abbe061b7ba5091df0d1991b06bdc24cc660d05e06e33ee2ab980f0d72c61e laundry-3-total-seed4086.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 f759791b763fe5ce202e355b976169f52e8ecf004443305500f29ab80e5dbe31 laundry-3-total-seed4087.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 de764d3bc60967b73349d31e8d65e9723e42d15c113ca6ef4f9b6fd1ab8c8393 laundry-3-total-seed4088.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 f9da9739db9f7ded5352188569534a2bc76ff1665a2369e0708ba539a1408bca laundry-3-total-seed4089.jsonl (episode): grasp +6, observe +12, set apart 0 grasp / 0 observation
  - log sha256 6fb7fb2d83e876ffe22e18c62b75b9de9765e194ea195ff7c6bcae7f04ebd5d4 laundry-3-total-seed4090.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 7be4d63f0a802ff6f12e07541bedf2c55bda666ae79c65cf5a523f3d32b4578d laundry-3-total-seed4091.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 e4598c4f89eff820c85f342ef35aa3f83be510acecda820f2835373b365c2215 laundry-3-total-seed4092.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 4eff0470dda67686ee12c99522feb0711b6519f27434c4d5d2a9bde0048bf717 laundry-3-total-seed4093.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 400479f4b8f984170cb276ffbef47afadb17263a0597c2937695e3ba1aa6e2bb laundry-3-total-seed4094.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 fd5cf455a5be251ce3ca4492e77ede1110874fa5cfa4459d37ffd3cf3c836206 laundry-3-total-seed4095.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 dab7c1e3ba36a1004c9d23b7cf07629cb120ca573bb04ff3cefd5f76e94590aa laundry-3-total-seed4096.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 30d98a691d7556e9f9cfe991baf9346f45d991a2756d6feaea105a9f09f54cc2 laundry-3-total-seed4097.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 9aa21f57c53d73cb8f4254c9261fb50abc78c9a60d4bf1bebe45f47776b5e8d7 laundry-3-total-seed4098.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 0e02e0ef3d7593e9823a3d85e9a40034392725d62781b3c1a2bd401a447d3a38 laundry-3-total-seed4099.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 d27676b26f58104fff5fc4f2e29c561533c61365db90446efca059648f2df1b3 laundry-3-total-seed4100.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 664aded86807db918c539ee17eee38a7688ea2a75496e8d90da264c8409cb467 laundry-3-total-mdp-seed4001.jsonl (episode): grasp +2, observe +4, set apart 0 grasp / 0 observation
  - log sha256 2dfc9a557db017166565f356c6ed28060ca9ebee8f379269d8f68581db7b2f2f laundry-3-total-mdp-seed4002.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 be55110bc3dd1123b1b242d103814321f92df269aaf9ab567c5ae0d5d6d822a3 laundry-3-total-mdp-seed4003.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 4dad91b617a8f0a8cdae495849e227d448ec227f7c1994c459f65da0f87001d8 laundry-3-total-mdp-seed4004.jsonl (episode): grasp +3, observe +6, set apart 0 grasp / 0 observation
  - log sha256 c9521b3bb22fa9a6a3337e0ed957b17084954ed7c6534182c508898e40e5e6ad laundry-3-total-mdp-seed4005.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 188cb5645c42bc7c6004d0aa835b12d2f457983b48d7c3e5d288c6be7d09eace laundry-3-total-mdp-seed4006.jsonl (episode): grasp +2, observe +4, set apart 0 grasp / 0 observation
  - log sha256 76978c046cbb6c34684e9ef3534d7ca028476178ce6842fb371419a3842d5121 laundry-3-total-mdp-seed4007.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 b6c0a6fcf6cd1ac9cec3453830111c22d252083852620f70df77b6bad8ea97fa laundry-3-total-mdp-seed4008.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 ec28f51fc94cc0e6c98cd2e0c2f8eb44e1ba2a38b8253c60a6d10e96fec02b25 laundry-3-total-mdp-seed4009.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 db0d29a7382e836fc66b0684898030466ad7171ef8837b8482f1c35a43156f36 laundry-3-total-mdp-seed4010.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 a9a1ba035918afcd79db1b0ea4b2590f2ea7c3d05fe77a03590c6defcf7127eb laundry-3-total-mdp-seed4011.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 fb59a66a4f414b2a93e5f81560253ca5b2492576a7ba137b91dc93cc7fe1ed22 laundry-3-total-mdp-seed4012.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 395c1e26fd25f38925d7481081d329836d7de76f010f93ec0e1ee635221b3322 laundry-3-total-mdp-seed4013.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 39d8814f9b5bc1ac720b0eed4bb2b209ba729080abae73047e4d44b75c16262f laundry-3-total-mdp-seed4014.jsonl (episode): grasp +3, observe +10, set apart 2 grasp / 0 observation
  - log sha256 94c5fc5794184d6a26e281e8aaf60c9247827c01c113e52b5c6f3c9b76a31d23 laundry-3-total-mdp-seed4015.jsonl (episode): grasp +2, observe +4, set apart 0 grasp / 0 observation
  - log sha256 7c47690b6fc0e8a8f9d2487754a71ef3801b93cf3f19a9f6319b7cd8e6048a3d laundry-3-total-mdp-seed4016.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 a98f12aebd40d1c6b4e6ab7df9d4475f7173b743e35ca9a5da617865a5131799 laundry-3-total-mdp-seed4017.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 cc92f5d8e4876a38f2701f84ec5150d9c191301f01da7f9655f32f7952f06f73 laundry-3-total-mdp-seed4018.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 fdd484720f6e5151e7533dae6fc5401f3112d9452b25b27f41dc3822317a3e48 laundry-3-total-mdp-seed4019.jsonl (episode): grasp +2, observe +4, set apart 0 grasp / 0 observation
  - log sha256 4ba95bfdb152aee59734de8448968df57eaf18357bfcbac4b1499dfca34930d6 laundry-3-total-mdp-seed4020.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 4f5e41f4b3cf8efed9502c6a735336539ca8ba43f84fb8c6560e956cf64cf701 laundry-3-total-mdp-seed4021.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 2abec86ed1b20066b8427bf802b02b8f53a707eb953310d6315fdfd820b4768d laundry-3-total-mdp-seed4022.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 602c068fb7149e61d5d9e757d9d1028497e6c551598953696c65d89ab4a7040e laundry-3-total-mdp-seed4023.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 e2aec024693c21c2928e892e9095c02cf8cac6b88ef10b14b0a48c8fd42d21f2 laundry-3-total-mdp-seed4024.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 269ce08e90fb0fd514f31769d0fb8c9a16781a438054ac68431f3a1089c1a559 laundry-3-total-mdp-seed4025.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 5cba32311ac5a789d23812aefdf9951b21c02b97b6a17467d533e2a25c41e657 laundry-3-total-mdp-seed4026.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 2a0af405ab1508fc14f6e27271c2fa94a57247df3517b59a8fc1560810573367 laundry-3-total-mdp-seed4027.jsonl (episode): grasp +5, observe +10, set apart 0 grasp / 0 observation
  - log sha256 eda8ae8e29960cb171a1f9103936dff5b7d614f65d6419bc2da161a64c654bb1 laundry-3-total-mdp-seed4028.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 97b11ca2aa36acfc86ecba862971f078a6c34496dacb9a54ac098681ea2c6dd8 laundry-3-total-mdp-seed4029.jsonl (episode): grasp +4, observe +8, set apart 3 grasp / 6 observation
  - log sha256 c42f57bd9278d265dabc915c2cbcba130ba3c1f7c3bafdcd6771f068144c532a laundry-3-total-mdp-seed4030.jsonl (episode): grasp +2, observe +8, set apart 2 grasp / 0 observation
  - log sha256 8d2d472211a5a5bff549cfac9c733c61121cdd33c87f057c243ed61941447118 laundry-3-total-mdp-seed4031.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 799f6398d848c53ae62e78004df997a99fb7cac8c04798db63c81bdd87320ec1 laundry-3-total-mdp-seed4032.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 4f34d43e0c538c79f633af69421f4d1f4e54c6e26a9a92c2c539212091d4ddb3 laundry-3-total-mdp-seed4033.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 55aeae76bb03fd63ac81b8f4295225308b3cca48a4619ced4455a90bec044c4c laundry-3-total-mdp-seed4034.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 ceb264b6867eefe92246fdb30664a3c122a2720538615224fa8249e1aa4f1fd4 laundry-3-total-mdp-seed4035.jsonl (episode): grasp +3, observe +8, set apart 1 grasp / 0 observation
  - log sha256 daea3f4508ed2efcd56fa4f96b3d50250036b17a7575fe6da0bc40c7d32d17cc laundry-3-total-mdp-seed4036.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 32ab426a0bc3c613af4b85714022eb43328c08eedfeb19250e84b4b415978a62 laundry-3-total-mdp-seed4037.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 b11abc84a11dfa8cf3d27dee8c9827bdb7f97c3108d64fa8d34109c359948a7b laundry-3-total-mdp-seed4038.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 79b404ada1ea1103a5fefad0f5e0e765a8d5c124fcd7aeb9297658e94ffa82b8 laundry-3-total-mdp-seed4039.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 58acd8fb754276e2ad7ed173874b90b4830f8e343e14964cf45f17de162551e7 laundry-3-total-mdp-seed4040.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 ee0eabd1dd8f67fa3193ac9982d427222d1ceadd9eb9c4f7a2160ffdfd8a669f laundry-3-total-mdp-seed4041.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 f8091114ca17415dd331c6f93182f00028b2df529f7fd87388c200a40fa40662 laundry-3-total-mdp-seed4042.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 7cd9c948442974096c1e57d279620f42b0bf47a6e75bb3098ddc5099bdcb48e4 laundry-3-total-mdp-seed4043.jsonl (episode): grasp +5, observe +10, set apart 0 grasp / 0 observation
  - log sha256 c133d80feb88056312e6a5337e6e2ee3c7125031568e193432a70b1af9926ad1 laundry-3-total-mdp-seed4044.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 b292e07437b7af038326055e9699f6ada178d23212aa82dd1e84e082c7ae890b laundry-3-total-mdp-seed4045.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 91b641dc900b13886cde0a2ffa8438e4c663e05c896cc36f0f1ae5694bcb38e9 laundry-3-total-mdp-seed4046.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 26ed4be63de813684d603b209933df78b289cbd306c12a30f3aefa2dd0037369 laundry-3-total-mdp-seed4047.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 d826837ba2dc1c418cf76d58b0dee5332535c366b4604b25df5575cfaee547ec laundry-3-total-mdp-seed4048.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 897d1b8ef87bd7a263ebbd95b0327a908b922876e5ec2dfb71ecaaf2a0a3b1e9 laundry-3-total-mdp-seed4049.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 ef18587bf578762748ec1a799394c526f44073ece082d0c5e19af63d9c2fd01e laundry-3-total-mdp-seed4050.jsonl (episode): grasp +3, observe +6, set apart 0 grasp / 0 observation
  - log sha256 1f93a285d33e79eb4da4b1b6afd95b41f03a560a56ea148e4d09d3433470d582 laundry-3-total-mdp-seed4051.jsonl (episode): grasp +4, observe +12, set apart 2 grasp / 0 observation
  - log sha256 5f6bb4264761049ad34486fc042e86b38cc3c792577636214f5965c4a62c8c2a laundry-3-total-mdp-seed4052.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 e0eb4e3faf8ed2fb8177798edfd87abb86bb0909babfdcd2732d5426dab4db5d laundry-3-total-mdp-seed4053.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 ca398ad11aec96e09afc463ae6bceed264c4ce6f4d872c979ed7adbf4ca9e220 laundry-3-total-mdp-seed4054.jsonl (episode): grasp +22, observe +46, set apart 1 grasp / 0 observation
  - log sha256 3b97657d7eae51acf5d7f4f302cad1c873e24558838471c9c99c7a9ebd36b252 laundry-3-total-mdp-seed4055.jsonl (episode): grasp +5, observe +10, set apart 0 grasp / 0 observation
  - log sha256 cbfe5d90345e9ffb3149876c19e571957668d8faa4879882160ab26b87e51146 laundry-3-total-mdp-seed4056.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 ae0a161533363880d97da4cc243a9d0f46ec1c8a98c23d74e4d8c9cf1a8d2597 laundry-3-total-mdp-seed4057.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 d36a45f4abcc1e2b81a32a6f6272756374c2e6d09c243d4a9c31c6d528730387 laundry-3-total-mdp-seed4058.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 1b4addcbb84fed538300cfe1c4d29e0bb190338679a264ef3d76a5879c3ac01a laundry-3-total-mdp-seed4059.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 90167f326743b33fc42617b92498f9bc3b1932340acbec8b2acc1390312cc9c9 laundry-3-total-mdp-seed4060.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 b2f3ee5510d3b1836563c587e0fe8128e1e8625ec515ac613c31132654eb361b laundry-3-total-mdp-seed4061.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 7dae5ac17ce8cda723df12481ac532e781ac8f429e6571740a7bb384cea0c38d laundry-3-total-mdp-seed4062.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 420f8984b6f90b06363d1256e2a250373fb75de31203db0d3b977484768f2c5e laundry-3-total-mdp-seed4063.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 d011ef32eefca457fcff316ad687664ffd1ed4244e36845269d2c20f4fa98b79 laundry-3-total-mdp-seed4064.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 7e96486d6ad99c4d75c008b834e91f116d94b9fd3adb7b2ea79c16248234b4fa laundry-3-total-mdp-seed4065.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 503dc5c6a9d9bf993f6c8785993b09d6041d0ecada31d6e81de333decde8eab7 laundry-3-total-mdp-seed4066.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 2346c9f82b260b5fef06ce33a586e58c4071b5d3de7188ed40131c3c7757757d laundry-3-total-mdp-seed4067.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 61c0714c6054d835ba209d13008618de75cba7cb37385e737e289440da829ed2 laundry-3-total-mdp-seed4068.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 011c82ec0efdba440806327f717e2f1478d6328b4cd9a23ec415fdc860ded529 laundry-3-total-mdp-seed4069.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 ee7d9e88fbfacca3bd4912cadc79e95d717582cc9db0e52ef95a21b1fdf3c94d laundry-3-total-mdp-seed4070.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 49551a70f23381609f37e4ab37b5a71039d8c3fac99afd760fd6aa4c637b25af laundry-3-total-mdp-seed4071.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 c10120093f7c01bd9761de7c95fa2acb96170eae73f165b9d36c3d69fc20aa9a laundry-3-total-mdp-seed4072.jsonl (episode): grasp +2, observe +4, set apart 0 grasp / 0 observation
  - log sha256 0f73903bb7e4f3d2c859d77f213429e043a791d8f085e9c6a7f0b3bc07e78255 laundry-3-total-mdp-seed4073.jsonl (episode): grasp +3, observe +6, set apart 0 grasp / 0 observation
  - log sha256 b8b7f51a8d2c9778bac2a6cd3da239e3cd45b627a2fc6dd09184bb2abaf74ce9 laundry-3-total-mdp-seed4074.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 e3de2b27759669dfc0e5b5f42f4696699e0de2ecf79401423dce3b4f10b4d5c7 laundry-3-total-mdp-seed4075.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 e94beef2e045d4b0c1adcc8518fea500f62617a36175a73effeb76de817a3e7b laundry-3-total-mdp-seed4076.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 817f28926effaafdfba6f4829b21fd565f37c4163fb96922dff057d28711091e laundry-3-total-mdp-seed4077.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 e84f4440473725e46d03d786e401a9b3ebc9aafee3e4b5085e1e624dfa0a481b laundry-3-total-mdp-seed4078.jsonl (episode): grasp +3, observe +8, set apart 3 grasp / 4 observation
  - log sha256 b9c34520a31938160a5cea079d445116e75f4137f31ab625be8e29005efc07b7 laundry-3-total-mdp-seed4079.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 31ac04457d7ac401769780d1c3fd8438875e65b492717b44b0d1a5fe9417af26 laundry-3-total-mdp-seed4080.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 6f8fda4a2819ec4114426a4aab6c2438d838fece3dcedf363eb9cdf440e5fb8a laundry-3-total-mdp-seed4081.jsonl (episode): grasp +2, observe +8, set apart 2 grasp / 0 observation
  - log sha256 ea095d50417741bbb42f0ce64df0d640394e5eaf874def7477c25212a33672c9 laundry-3-total-mdp-seed4082.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 51c6ddfbdd335d436f59818e96fc8a3fd0bba4b4e1e72a55142ec06fb7c2b7b6 laundry-3-total-mdp-seed4083.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 444bab3488f4e463bfed22f50a0a271ffd52490d6fb98964e790bf12c4cc5dcd laundry-3-total-mdp-seed4084.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 ff3a81c2e1c622d00d352a1d423d167824de106ee1cead37c4865785a6676abc laundry-3-total-mdp-seed4085.jsonl (episode): grasp +5, observe +12, set apart 1 grasp / 0 observation
  - log sha256 1d58e7423faf1e0420e3d756a4bb0ff10747aa77ae6e43f87aadc25a095547c3 laundry-3-total-mdp-seed4086.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 8e444e8053937d9b6d3b0939497d2535bfae36116ade0fee7526681f113992b4 laundry-3-total-mdp-seed4087.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 02d1272760d7c29eccfeddb9712a721a22d91be9fcc07fe5819ef98677a0cad5 laundry-3-total-mdp-seed4088.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 ef7cc28a461a78c3048c1090812aa0668c633406fd27c82f66c5d914ef452407 laundry-3-total-mdp-seed4089.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 df55420f83cf65774ad4928a403d33a2c4c9f2838194f5766490593450a6550b laundry-3-total-mdp-seed4090.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 43ee6d06a1559c51b631c0ef89a7724c328b51943899305a35324c87b2eb4d29 laundry-3-total-mdp-seed4091.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 a577c758235b39e5ff2dff1fad675162827fe95d25b447c2d82a76e5e19f0f73 laundry-3-total-mdp-seed4092.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 e4607e407aaa6fa5ba9d154bd24e5c689c36078197e4ef598b94e04213d56d96 laundry-3-total-mdp-seed4093.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 08bbc8f1afa67854a191c955811523ffeceef4c3e1ef0ded066745d31fb4ca55 laundry-3-total-mdp-seed4094.jsonl (episode): grasp +9, observe +18, set apart 0 grasp / 0 observation
  - log sha256 be3721339ac4efde3a7f75813a363210006063c18cf0d6cb037ad9f66f696d32 laundry-3-total-mdp-seed4095.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 ac7f852ea17d212e9345f465317df09d16c98c2d151804697706e0df1595510c laundry-3-total-mdp-seed4096.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 69da93c5f076c5be4d96174077814cbd137ee5349fead53ecdb3416b8b5240c2 laundry-3-total-mdp-seed4097.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 9f3fcf1b1e1e0dfdc0f752d6f4f19ebaeef24a260dd5c3d0422ebc15c5f72d06 laundry-3-total-mdp-seed4098.jsonl (episode): grasp +2, observe +8, set apart 2 grasp / 0 observation
  - log sha256 668364a8627896d933d2498854e27da888d8d26a4f49ea4ac8462bcb4cd29529 laundry-3-total-mdp-seed4099.jsonl (episode): grasp +1, observe +2, set apart 0 grasp / 0 observation
  - log sha256 1281fe1cd35f2bd7ecff41e18ca10943df15a2ce685ed4f7cc4c512b25db5438 laundry-3-total-mdp-seed4100.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 0c77dfb9d1ce61f15f6d858bc2b745ca967f48be923b1cb4c69f4cc55086f28a laundry-3-partial-learned-seed4101.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 89f2e3c7e61882556b06c2c767c4e75c759fe786eec3c24fe975ed65ac353e15 laundry-3-partial-learned-seed4102.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 9af5572be7c60632da69f26ac4744bc332940ece92d7c5e29542857f26017137 laundry-3-partial-learned-seed4103.jsonl (episode): grasp +7, observe +18, set apart 2 grasp / 0 observation
  - log sha256 ed2063c69b8694bf09e49ae244ac65de4994891581187702a7cd6b8f9debc09a laundry-3-partial-learned-seed4104.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 2c742d914230d1971d5a4d2ee0cb5b6e392720f8ea314736faa021ec97fb012b laundry-3-partial-learned-seed4105.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 65769499ea24390481d24a6c6731409e3a8dc5b8f5be2826c44a0699a49a6b8e laundry-3-partial-learned-seed4106.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 b272cf1a4ed6b1b04eca08211211aaa8cd4e9919547b3159819bf745e542e81b laundry-3-partial-learned-seed4107.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 3767164c889a5ac7f7b4f4cee5e2c46a7b9f4c00c66c6bef7ffcfc3f99a9c7d9 laundry-3-partial-learned-seed4108.jsonl (episode): grasp +16, observe +34, set apart 1 grasp / 0 observation
  - log sha256 12754f7d6a808dfb80baf5b588b11fb5e115d7770262dcd44e8bacb2723bf08e laundry-3-partial-learned-seed4109.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - log sha256 8f83f91528934e559a2e4bf688c100843d7c71d54da53da5f7b5ddde71fec96c laundry-3-partial-learned-seed4110.jsonl (episode): grasp +5, observe +14, set apart 2 grasp / 0 observation
  - log sha256 32fa8ff841fe37828874a91f544192aa9bc6a2ecab87cca0b48dae59a4d58b3f laundry-3-partial-learned-seed4111.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 3e59d3edeb2a81f8081ed131f0659b8b6089884fe0879abaa3980fb4406915d8 laundry-3-partial-learned-seed4112.jsonl (episode): grasp +4, observe +8, set apart 0 grasp / 0 observation
  - log sha256 98afa3821a79428c7835105a5dd321867b81ffb278a8160ba69b1693d6757331 laundry-3-partial-learned-seed4113.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 aa2aa43c2f1629be2dfc84a0b9ec0e73d1c9b3e03efad3214da1d15af3bfa7d3 laundry-3-partial-learned-seed4114.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 9461805bb9a1bc9fa8affc1200466c770ea22ac464514ee23144e17a13931cff laundry-3-partial-learned-seed4115.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 9767a0271aaea0a4d3beafa4b5885561f1fa14a3382387078775e827726be464 laundry-3-partial-learned-seed4116.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 fb9861f100aa0f724bfa223a9039e121ac09c98ac983004fe02475d5ca3559ef laundry-3-partial-learned-seed4117.jsonl (episode): grasp +4, observe +10, set apart 3 grasp / 4 observation
  - log sha256 82a72ed29e755ec258c2691a6afb28973ea33f0adec0e47d770702be948cab25 laundry-3-partial-learned-seed4118.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 f85519a909abe268bd04549168d970d5c8dc2523736b5fa98411eb9ac962557e laundry-3-partial-learned-seed4119.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 5ef880a3c9ec5f98580c3526d3eb003ec301f5f128a3031f5449ab0f6eeb7fa0 laundry-3-partial-learned-seed4120.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 711e4cf8c33792c234ef854b3da7ea0e696c463f1537b676d597297b26946246 laundry-3-partial-learned-seed4121.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 7d92f2ebd6bb5c3ab495478277fb3d597f8a2b2c89147515df99bfefda5cb0c6 laundry-3-partial-learned-seed4122.jsonl (episode): grasp +18, observe +38, set apart 1 grasp / 0 observation
  - log sha256 981a352be72e35800b1474ba8e85921537437d128aa1a600f559c663cf4cd21f laundry-3-partial-learned-seed4123.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 7dbeff4a610e1457a3179fae5165a30a47dc42d81b4ccf18249d3f2b1d91ca50 laundry-3-partial-learned-seed4124.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 acf65caf7a80a48c58b99a96fd46c8023d678be5524119325066804f7d747518 laundry-3-partial-learned-seed4125.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 ab0fb0507385698d003c1aa3d313d911f19ea8a4ff1d7002d5e356178f819bcd laundry-3-partial-learned-seed4126.jsonl (episode): grasp +31, observe +68, set apart 3 grasp / 0 observation
  - log sha256 a1172df8b8ae0b95ee2c7eaf095316e318724dd4543a0e001b681a20f3ea918a laundry-3-partial-learned-seed4127.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 46333563f54046c7e3cd9b62458cdae2640a542cf7b72bc2859208a99c9f1769 laundry-3-partial-learned-seed4128.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 e5794b8eaafa72ffac66e69d8344041413a8f716042f8ef242877e84b03f5e4c laundry-3-partial-learned-seed4129.jsonl (episode): grasp +10, observe +22, set apart 5 grasp / 8 observation
  - log sha256 ccfdd83af77e77844c34ae4bb28b8cb6507f5c64330ae3a585fa39ea4c8af918 laundry-3-partial-learned-seed4130.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 36773719e530b6efaf1b2ee450a7e043f691cb420c5b2cf8c9feefe0ec7f6784 laundry-3-partial-learned-seed4131.jsonl (episode): grasp +10, observe +24, set apart 2 grasp / 0 observation
  - log sha256 2b085240d7ad41c3c586f573da3994db3186a7125d21a890edb45ffc23bbd325 laundry-3-partial-learned-seed4132.jsonl (episode): grasp +38, observe +78, set apart 1 grasp / 0 observation
  - log sha256 3f7bfe57619d3eb0b1164315eb6ad9558ce330fb6dafdb456e99cd497d03b6c5 laundry-3-partial-learned-seed4133.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 6a5171aa4c9e8264469369a5c8251ace8385e48c59c2dc6e061c9df82e604f39 laundry-3-partial-learned-seed4134.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 024d37804d52cd0321f1d30bd32935ce43737b92c6d3335651e178ca05705da4 laundry-3-partial-learned-seed4135.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 42399df8fbb4d6a9a5587f5a6cd1988fe3b1b63beddedeb7d287f2270d0ff828 laundry-3-partial-learned-seed4136.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 a69abd09850fabbc71a7ca95bacea7558967778921e1d8e45971be4336fc8da6 laundry-3-partial-learned-seed4137.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 e7c354a785da6c08ccd470b05fe04b23705601f54fae945aed48cc4f0471dcef laundry-3-partial-learned-seed4138.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 9b7cb97e0ba0bfe5a5ebd15ce47ae13434f7333a1afb4af5146210ddd9c551d7 laundry-3-partial-learned-seed4139.jsonl (episode): grasp +24, observe +50, set apart 1 grasp / 0 observation
  - log sha256 2878de8197c9e0b8b2ab1c14a00da8a7e7705410ba47219077485981e916e56c laundry-3-partial-learned-seed4140.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 ec86bf70b3feabf9f7f58192c5de270279655f2c00fa2fc819f091d644c766c0 laundry-3-partial-learned-seed4141.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 0b4ea96614d400ecad6a6ba399abbf609c7765eb44662c8dffd37788babc9e66 laundry-3-partial-learned-seed4142.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 e40eb54a9b5917ab597b1b6c7ea340d8005299f583c88a8aa08a920d588f2b47 laundry-3-partial-learned-seed4143.jsonl (episode): grasp +8, observe +18, set apart 1 grasp / 0 observation
  - log sha256 dfb32dd796538a1c53f8686e8a917a4c09dc9867c11af00f75b7201750919aa5 laundry-3-partial-learned-seed4144.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 dc4a30fdf7a86746095aa6326f6db113b5a4e0b11be637fde5b67e8a4d8672e6 laundry-3-partial-learned-seed4145.jsonl (episode): grasp +11, observe +26, set apart 2 grasp / 0 observation
  - log sha256 7bcacc9215ffca717d9b68baafd6f2ddb07d6fd90463f96e2e8d6c2afc02eaa6 laundry-3-partial-learned-seed4146.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 c3d32b9d60ff7a5aa077dba5ff10265fc6a96556eca2f4fe024d141fdc2df1ff laundry-3-partial-learned-seed4147.jsonl (episode): grasp +19, observe +40, set apart 1 grasp / 0 observation
  - log sha256 ca8a728317f22322b16cbcd4caa4d535c54341740bc8dec87214d68e2133780a laundry-3-partial-learned-seed4148.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 3179ef3484e8f91fd70a4a2d3955c046af27eec9e420eb810d71c89153e8f1e1 laundry-3-partial-learned-seed4149.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 647286c74838e07e8253ebf547ad8a6e410a4c740a6cd699fd1c1487143514b2 laundry-3-partial-learned-seed4150.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 6ef28a5a3d86ea733c75eb721f3432a98a056777ebf164da28c014857c0288c8 laundry-3-partial-learned-seed4151.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 7a7e212e371acc27ed37f2ef275f91bf1f0b19477ee88b0fb76bd10591f4adf1 laundry-3-partial-learned-seed4152.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 8002231eef303226bb9c2afe67e81cf5fc4c1b7cdbe77357fdb45f2df0e58517 laundry-3-partial-learned-seed4153.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 cee1caa42a8a32d2335ee50fa13cf4e6888e794573bd9b1cea35d2f7226b47f5 laundry-3-partial-learned-seed4154.jsonl (episode): grasp +5, observe +14, set apart 3 grasp / 2 observation
  - log sha256 89db6e6ad6baad8e6e50dfc4fa98d9e194ba5b2f4cdfabd0a18fe015b93419bd laundry-3-partial-learned-seed4155.jsonl (episode): grasp +11, observe +22, set apart 0 grasp / 0 observation
  - log sha256 45867f12b32884b80cdadc906648059fdc29a414a027f674594cb65b01cc995d laundry-3-partial-learned-seed4156.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 3a5a58ad79be7345792f0d64b1d3e92c2b23cb4da8666d03534ae6ed7279e7b6 laundry-3-partial-learned-seed4157.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 051ef92af2a56063c6d0941f0d5a97d497196ac4d89a38c9ba7e5a5ea8de6507 laundry-3-partial-learned-seed4158.jsonl (episode): grasp +9, observe +20, set apart 1 grasp / 0 observation
  - log sha256 65e1e8f6a18941e2ab90fa9871c9f8e0d317eba9d93f8d73c2f3e4e2d8c8e2f7 laundry-3-partial-learned-seed4159.jsonl (episode): grasp +26, observe +52, set apart 0 grasp / 0 observation
  - log sha256 43984862c118619c2ef7d7e7f58ea6f62a479cd66acf80f6a931deebbebb8cf8 laundry-3-partial-learned-seed4160.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 669934474ec652f16903d93b007270792e879a31da0e27ea0744bd32b30286a7 laundry-3-partial-learned-seed4161.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 f5072f312ebd6c1044c865c07ba4b220dc2bfe539b43a623a6d6556ac3d7d1a3 laundry-3-partial-learned-seed4162.jsonl (episode): grasp +5, observe +14, set apart 2 grasp / 0 observation
  - log sha256 94ad2060e5b5d4ac0060727372add26141d7e95e0afbab0c2ae5d7d7912f3fb6 laundry-3-partial-learned-seed4163.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 b2834d932625bbaeaa3e4c7cd142bfe3904f3344d751232745f4a1f53577508f laundry-3-partial-learned-seed4164.jsonl (episode): grasp +20, observe +42, set apart 1 grasp / 0 observation
  - log sha256 72f3823a5447a4d91c89f76f235f8ea8eb826e9f39887eded01e28d08efd1f6d laundry-3-partial-learned-seed4165.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 f562cf1202ba9849d557c5409ebd45e4e0270e99d4e2958179c504af3eba6c8a laundry-3-partial-learned-seed4166.jsonl (episode): grasp +27, observe +56, set apart 1 grasp / 0 observation
  - log sha256 4c4a6bafef751a47708717728731998fa6d16519f267bec23cf20f6c1da60296 laundry-3-partial-learned-seed4167.jsonl (episode): grasp +7, observe +12, set apart 3 grasp / 8 observation
  - log sha256 fb6ba1453b2346848b8ec351bc8348e82c506bd73e5b5227be9108fb58d61440 laundry-3-partial-learned-seed4168.jsonl (episode): grasp +27, observe +58, set apart 2 grasp / 0 observation
  - log sha256 b53a9b2cb418ca483f57f36f2bc01f9fdfaf5e5c8c7e77c2db9e646ffb304890 laundry-3-partial-learned-seed4169.jsonl (episode): grasp +22, observe +46, set apart 1 grasp / 0 observation
  - log sha256 f01a00309100521dbdd8c3747e1f76e9144c343d8ed4a5616f27e46679e6943a laundry-3-partial-learned-seed4170.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 45ccb781b4c4e838f47d2c5ef0ca45ced88ab1915a8ea0a9b993be617499a023 laundry-3-partial-learned-seed4171.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 c7cefca9cebe7ad4cbb1c0341f77fe192ddcf4104981be9e905baecf81e1a57c laundry-3-partial-learned-seed4172.jsonl (episode): grasp +4, observe +10, set apart 1 grasp / 0 observation
  - log sha256 babcf0f7c2f62494150fa6dc2bbaaaaa53da5ab6239236173be1189f59774025 laundry-3-partial-learned-seed4173.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 f21d9acb95266ceff1fbd4a425d628fd9679eb78faba9cc301fe723e6479348c laundry-3-partial-learned-seed4174.jsonl (episode): grasp +32, observe +66, set apart 1 grasp / 0 observation
  - log sha256 e2e909e47c2c8e688f08063fff6321147a6bb6cd3ba8f19e31d99254260221d2 laundry-3-partial-learned-seed4175.jsonl (episode): grasp +21, observe +42, set apart 2 grasp / 4 observation
  - log sha256 d35467103fbbddb6d6987d6aa3748f80303bac19be9c3ef3922a2da06028a0e5 laundry-3-partial-learned-seed4176.jsonl (episode): grasp +14, observe +30, set apart 1 grasp / 0 observation
  - log sha256 ccc4cdae2167e2d369b0b6211bd5fedd70971573c45097929d0168f79642de07 laundry-3-partial-learned-seed4177.jsonl (episode): grasp +17, observe +36, set apart 1 grasp / 0 observation
  - log sha256 2cbe9b914738d7adaea854dc005ffbaf0582f925a009882c7388b062c3ee811b laundry-3-partial-learned-seed4178.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 351175e5cd9b29b395252b95159f54e98e80c753e409decbb095c5b6045bc137 laundry-3-partial-learned-seed4179.jsonl (episode): grasp +34, observe +70, set apart 1 grasp / 0 observation
  - log sha256 93bde93c7f6a9a074ff4e8a2c985ac93cbb56706dbdf2db4441a94f69886ee53 laundry-3-partial-learned-seed4180.jsonl (episode): grasp +4, observe +4, set apart 3 grasp / 10 observation
  - log sha256 6bfa56cbcfa0073485b24f39ceef1f653c7d4c9c51ecc4455646a65184ff3d83 laundry-3-partial-learned-seed4181.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 6d20f4666dd3016830745c399d0304234fb8998ef28acd55299e42be5ee5a2e9 laundry-3-partial-learned-seed4182.jsonl (episode): grasp +20, observe +42, set apart 1 grasp / 0 observation
  - log sha256 c6fdc61e792a4e5babc8375bdd40bd37be50695a7847161d4a4d6922c13adbb5 laundry-3-partial-learned-seed4183.jsonl (episode): grasp +12, observe +26, set apart 1 grasp / 0 observation
  - log sha256 50a38047c4d8bc3fc14b30e0e5367f538430d2d22fbeeae4b46229261c1c6979 laundry-3-partial-learned-seed4184.jsonl (episode): grasp +21, observe +44, set apart 1 grasp / 0 observation
  - log sha256 add426e0694d5daab87c68164561d0510f9f9a2ccac5f7fac72cff07769d389c laundry-3-partial-learned-seed4185.jsonl (episode): grasp +13, observe +28, set apart 1 grasp / 0 observation
  - log sha256 579e68185eb57b0049f0ea851e98cac21c8968f41dda5fb59c63103c263095a5 laundry-3-partial-learned-seed4186.jsonl (episode): grasp +40, observe +82, set apart 1 grasp / 0 observation
  - log sha256 8da511a0df2bb72048283b28ea319e5f0efe918c2f3f47df312f2c1a3d2c0727 laundry-3-partial-learned-seed4187.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 2cc9721b2b083b9b69e6213b87f6eb561a7c755373a7cbf918f8a2edc113ccea laundry-3-partial-learned-seed4188.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 fdf9bde2fcd6cdbb0946998c0fe2f67505dc3534d50bab2885808e37946ed328 laundry-3-partial-learned-seed4189.jsonl (episode): grasp +30, observe +62, set apart 1 grasp / 0 observation
  - log sha256 2f6bc83aee102e6411efcfdd85c7c7bdbc1387654131c462806c1787d23d8b70 laundry-3-partial-learned-seed4190.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 613388099ba16fd7fb85a621d2daf91bd9c022de7929fc004e3eea8f59260d5f laundry-3-partial-learned-seed4191.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 e6d03dd349992992644fbd4e08c947e5561ea556d42a877ce55a78840cddd686 laundry-3-partial-learned-seed4192.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 a793775a5ed7488800ee5692f68c8579b53f0463df492d34057395b489bdf0d1 laundry-3-partial-learned-seed4193.jsonl (episode): grasp +11, observe +24, set apart 1 grasp / 0 observation
  - log sha256 e84b658d706296998d8ed0896e6437189169548cc30c2becb33d6ee60fd3c57f laundry-3-partial-learned-seed4194.jsonl (episode): grasp +6, observe +14, set apart 1 grasp / 0 observation
  - log sha256 1b4beaa8758aa8405a9a79b3bf807721c373a0fad3c56a68c52bc361c651b79c laundry-3-partial-learned-seed4195.jsonl (episode): grasp +3, observe +10, set apart 2 grasp / 0 observation
  - log sha256 ac6f17f80fc85cdecb2003471adb548953b2eb810fbeee0764e7f909a449d15a laundry-3-partial-learned-seed4196.jsonl (episode): grasp +7, observe +16, set apart 1 grasp / 0 observation
  - log sha256 e79fc39ae81e6cd2070b95cdd2e39eb8292d8516950dc2f12057cecc4fba3377 laundry-3-partial-learned-seed4197.jsonl (episode): grasp +35, observe +72, set apart 1 grasp / 0 observation
  - log sha256 c73847c12a0e233c8b800ff2cbc8c20f03ec1a561217b0772abdc060869240fa laundry-3-partial-learned-seed4198.jsonl (episode): grasp +10, observe +22, set apart 1 grasp / 0 observation
  - log sha256 1186541b37534edc678c380b1703ca5ca8ff7218b92ca445209f5d8d99d595c9 laundry-3-partial-learned-seed4199.jsonl (episode): grasp +11, observe +26, set apart 2 grasp / 0 observation
  - log sha256 28d969e4724c3b46435fcc86db1fdec6a469d5b0b98dcb170ae8ac5fe63cec49 laundry-3-partial-learned-seed4200.jsonl (episode): grasp +15, observe +32, set apart 1 grasp / 0 observation
  - added grasp[move L->R highest shallow/config-1]: [[0, 0, 0, 0, 0], [63, 20, 0, 0, 0], [11, 5, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R highest shallow/config-3]: [[0, 0, 0, 0, 0], [2, 1, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle deep/config-1]: [[0, 0, 0, 0, 0], [0, 5, 0, 0, 0], [0, 6, 98, 0, 0], [0, 6, 51, 207, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle shallow/config-1]: [[1, 0, 0, 0, 0], [18, 31, 0, 0, 0], [139, 37, 71, 0, 0], [15, 3, 1, 5, 0], [0, 0, 0, 0, 0]]
  - added grasp[move L->R wrinkle shallow/config-3]: [[0, 0, 0, 0, 0], [75, 105, 0, 0, 0], [463, 145, 322, 0, 0], [150, 46, 58, 41, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L highest deep/config-1]: [[0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 1, 4, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L highest deep/config-2]: [[0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 1, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L highest shallow/config-1]: [[0, 0, 0, 0, 0], [62, 71, 0, 0, 0], [7, 0, 2, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L highest shallow/config-3]: [[0, 0, 0, 0, 0], [9, 8, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle deep/config-1]: [[0, 0, 0, 0, 0], [0, 3, 0, 0, 0], [0, 7, 103, 0, 0], [1, 8, 122, 287, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle shallow/config-1]: [[0, 0, 0, 0, 0], [14, 40, 0, 0, 0], [125, 38, 73, 0, 0], [30, 32, 22, 12, 0], [0, 0, 0, 0, 0]]
  - added grasp[move R->L wrinkle shallow/config-3]: [[0, 0, 0, 0, 0], [83, 106, 0, 0, 0], [366, 107, 316, 0, 0], [114, 70, 88, 43, 0], [0, 0, 0, 0, 0]]
  - added grasp[remove L]: [[0, 0, 0, 0, 0], [4, 541, 0, 0, 0], [1, 27, 18, 0, 0], [0, 2, 1, 0, 0], [0, 0, 0, 0, 0]]
  - added grasp[remove R]: [[0, 0, 0, 0, 0], [14, 529, 0, 0, 0], [0, 21, 31, 0, 0], [0, 5, 47, 1, 0], [0, 0, 0, 0, 0]]
  - added observe[left]: [[2939, 3, 0, 0, 0], [1, 987, 71, 5, 0], [0, 318, 1126, 193, 14], [0, 113, 207, 236, 40], [0, 0, 0, 0, 0]]
  - added observe[right]: [[2612, 2, 0, 0, 0], [3, 1124, 111, 2, 0], [0, 278, 1016, 166, 10], [0, 123, 303, 469, 34], [0, 0, 0, 0, 0]]
discount: 0.95
rewards:
  remove_several: -100.0
  remove_one: 1.0
  remove_last: 5.0
  otherwise: -1.0
initial_belief:
  left: [1.0, 0.0, 0.0, 0.0, 0.0]
  right: [0.0, 0.25, 0.25, 0.25, 0.25]
more_than_three:
  4: 0.5
  5: 0.5
actions: paper
smoothing:
  alpha: 1.0
grasp:
  move R->L highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 124
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 3, 27, 0, 0]
    - [0, 0, 2, 32, 0]
    - [0, 0, 0, 0, 30]
    notes: clothsep learn added 5 samples (the provenance lists them)
  move R->L highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 31, 0, 0, 0]
    - [0, 6, 23, 0, 0]
    - [0, 0, 2, 28, 0]
    - [0, 0, 0, 0, 30]
    notes: clothsep learn added 1 samples (the provenance lists them)
  move R->L highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [1, 29, 0, 0, 0]
    - [0, 3, 27, 0, 0]
    - [0, 1, 0, 29, 0]
    - [0, 0, 0, 0, 30]
  move R->L highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 262
    table:
    - [0, 0, 0, 0, 0]
    - [82, 81, 0, 0, 0]
    - [29, 4, 7, 0, 0]
    - [19, 2, 8, 0, 0]
    - [19, 1, 10, 0, 0]
    notes: clothsep learn added 142 samples (the provenance lists them)
  move R->L highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 137
    table:
    - [0, 0, 0, 0, 0]
    - [25, 22, 0, 0, 0]
    - [20, 6, 4, 0, 0]
    - [18, 4, 8, 0, 0]
    - [14, 3, 13, 0, 0]
    notes: clothsep learn added 17 samples (the provenance lists them)
  move R->L wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 651
    table:
    - [0, 0, 0, 0, 0]
    - [0, 33, 0, 0, 0]
    - [0, 12, 128, 0, 0]
    - [1, 8, 133, 306, 0]
    - [0, 0, 1, 10, 19]
    notes: clothsep learn added 531 samples (the provenance lists them)
  move R->L wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 4, 26, 0, 0]
    - [0, 0, 6, 24, 0]
    - [0, 0, 1, 3, 26]
  move R->L wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 0, 30, 0, 0]
    - [0, 0, 2, 28, 0]
    - [0, 0, 0, 3, 27]
  move R->L wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 506
    table:
    - [0, 0, 0, 0, 0]
    - [30, 54, 0, 0, 0]
    - [135, 48, 83, 0, 0]
    - [49, 38, 26, 13, 0]
    - [19, 5, 3, 2, 1]
    notes: clothsep learn added 386 samples (the provenance lists them)
  move R->L wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 1413
    table:
    - [0, 0, 0, 0, 0]
    - [92, 127, 0, 0, 0]
    - [376, 120, 323, 0, 0]
    - [125, 75, 100, 45, 0]
    - [14, 3, 7, 4, 2]
    notes: clothsep learn added 1293 samples (the provenance lists them)
  move L->R highest deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 3, 27, 0, 0]
    - [0, 0, 1, 28, 0]
    - [0, 0, 0, 0, 30]
  move L->R highest deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 119
    table:
    - [0, 0, 0, 0, 0]
    - [0, 31, 0, 0, 0]
    - [0, 5, 23, 0, 0]
    - [0, 0, 2, 28, 0]
    - [0, 0, 0, 0, 30]
  move L->R highest deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''highest deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [1, 29, 0, 0, 0]
    - [0, 3, 27, 0, 0]
    - [0, 1, 0, 29, 0]
    - [0, 0, 0, 0, 30]
  move L->R highest shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 219
    table:
    - [0, 0, 0, 0, 0]
    - [83, 30, 0, 0, 0]
    - [33, 9, 5, 0, 0]
    - [19, 2, 8, 0, 0]
    - [19, 1, 10, 0, 0]
    notes: clothsep learn added 99 samples (the provenance lists them)
  move L->R highest shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''highest shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 123
    table:
    - [0, 0, 0, 0, 0]
    - [18, 15, 0, 0, 0]
    - [20, 6, 4, 0, 0]
    - [18, 4, 8, 0, 0]
    - [14, 3, 13, 0, 0]
    notes: clothsep learn added 3 samples (the provenance lists them)
  move L->R wrinkle deep/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 493
    table:
    - [0, 0, 0, 0, 0]
    - [0, 35, 0, 0, 0]
    - [0, 11, 123, 0, 0]
    - [0, 6, 62, 226, 0]
    - [0, 0, 1, 10, 19]
    notes: clothsep learn added 373 samples (the provenance lists them)
  move L->R wrinkle deep/config-2:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-2'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 4, 26, 0, 0]
    - [0, 0, 6, 24, 0]
    - [0, 0, 1, 3, 26]
  move L->R wrinkle deep/config-4:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle deep/config-4'', fresh piles (right) and robot-made
      (left)'
    trials: 120
    table:
    - [0, 0, 0, 0, 0]
    - [0, 30, 0, 0, 0]
    - [0, 0, 30, 0, 0]
    - [0, 0, 2, 28, 0]
    - [0, 0, 0, 3, 27]
  move L->R wrinkle shallow/config-1:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-1'', fresh piles (right) and robot-made
      (left)'
    trials: 441
    table:
    - [1, 0, 0, 0, 0]
    - [34, 45, 0, 0, 0]
    - [149, 47, 81, 0, 0]
    - [34, 9, 5, 6, 0]
    - [19, 5, 3, 2, 1]
    notes: clothsep learn added 321 samples (the provenance lists them)
  move L->R wrinkle shallow/config-3:
    units: counts
    source: 'twin calibration: grasp kind ''wrinkle shallow/config-3'', fresh piles (right) and robot-made
      (left)'
    trials: 1525
    table:
    - [0, 0, 0, 0, 0]
    - [84, 126, 0, 0, 0]
    - [473, 158, 329, 0, 0]
    - [161, 51, 70, 43, 0]
    - [14, 3, 7, 4, 2]
    notes: clothsep learn added 1405 samples (the provenance lists them)
  remove L:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', fresh piles (right) and robot-made (left)'
    trials: 713
    table:
    - [0, 0, 0, 0, 0]
    - [4, 571, 0, 0, 0]
    - [1, 46, 28, 0, 0]
    - [0, 7, 26, 0, 0]
    - [0, 5, 24, 0, 1]
    notes: clothsep learn added 594 samples (the provenance lists them)
  remove R:
    units: counts
    source: 'twin calibration: grasp kind ''remove'', fresh piles (right) and robot-made (left)'
    trials: 767
    table:
    - [0, 0, 0, 0, 0]
    - [14, 559, 0, 0, 0]
    - [0, 40, 41, 0, 0]
    - [0, 10, 72, 1, 0]
    - [0, 5, 24, 0, 1]
    notes: clothsep learn added 648 samples (the provenance lists them)
observe:
  left:
    units: counts
    source: 'twin calibration: one sample per area and trial (garments there against seen there)'
    trials: 8887
    table:
    - [4254, 4, 0, 0, 0]
    - [1, 1319, 71, 5, 0]
    - [0, 480, 1290, 195, 14]
    - [0, 190, 320, 371, 43]
    - [0, 45, 79, 75, 131]
    notes: clothsep learn added 6253 samples (the provenance lists them)
  right:
    units: counts
    source: 'twin calibration: one sample per area and trial (garments there against seen there)'
    trials: 8887
    table:
    - [3927, 3, 0, 0, 0]
    - [3, 1456, 111, 2, 0]
    - [0, 440, 1180, 168, 10]
    - [0, 200, 416, 604, 37]
    - [0, 45, 79, 75, 131]
    notes: clothsep learn added 6253 samples (the provenance lists them)
